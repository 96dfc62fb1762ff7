#pragma once
// A small C++ layer over libpq for the shared lexicon (internal to the lexicon): one connection,
// statements with text parameters, transactions that roll back unless committed, and COPY FROM
// STDIN in the text format. Failures throw pg::PgError, whose message never holds a password.

#include <libpq-fe.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace signwright::lexicon::pg {

class PgError : public std::runtime_error {
 public:
  PgError(const std::string& message, std::string sqlState)
      : std::runtime_error(message), sqlState_(std::move(sqlState)) {}
  // The SQLSTATE of a server error ("23505" unique violation, "42501" no privilege), or "".
  const std::string& sqlState() const { return sqlState_; }

 private:
  std::string sqlState_;
};

// A parameter: text, or SQL NULL.
using Param = std::optional<std::string>;

class Rows {
 public:
  explicit Rows(PGresult* result) : result_(result, &PQclear) {}
  int size() const { return PQntuples(result_.get()); }
  bool empty() const { return size() == 0; }
  bool isNull(int row, int column) const { return PQgetisnull(result_.get(), row, column) != 0; }
  std::string text(int row, int column) const {
    return std::string(PQgetvalue(result_.get(), row, column),
                       static_cast<std::size_t>(PQgetlength(result_.get(), row, column)));
  }
  std::int64_t integer(int row, int column) const;
  double real(int row, int column) const;
  // Rows changed by an INSERT, UPDATE or DELETE.
  std::int64_t affected() const;

 private:
  std::unique_ptr<PGresult, decltype(&PQclear)> result_;
};

class Connection {
 public:
  // `uri`: a libpq connection string or URI; PGSERVICE, PGPASSFILE and ~/.pgpass apply as libpq
  // reads them.
  static Connection open(const std::string& uri);
  Connection(Connection&&) noexcept = default;
  Connection& operator=(Connection&&) noexcept = default;

  Rows exec(std::string_view sql, const std::vector<Param>& params = {});
  // Statements without parameters, several separated by ';' (schema scripts).
  void script(std::string_view sql);
  // COPY ... FROM STDIN: `data` in COPY's text format (tab between columns, a newline per row).
  void copy(std::string_view copySql, std::string_view data);
  // The role the connection acts as (session_user).
  std::string user();
  PGconn* handle() const { return conn_.get(); }

 private:
  explicit Connection(PGconn* conn) : conn_(conn, &PQfinish) {}
  void check(PGresult* result, std::string_view sql);
  std::unique_ptr<PGconn, decltype(&PQfinish)> conn_;
};

// BEGIN on construction; ROLLBACK on destruction unless commit() ran.
class Transaction {
 public:
  explicit Transaction(Connection& connection, std::string_view begin = "BEGIN");
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& connection_;
  bool done_ = false;
};

// A value in COPY's text format: backslash, tab, newline and carriage return escaped.
void appendCopyField(std::string& row, std::string_view value);
// A text[] literal for a parameter: {"a","b"}.
std::string arrayLiteral(const std::vector<std::string>& values);

}  // namespace signwright::lexicon::pg
