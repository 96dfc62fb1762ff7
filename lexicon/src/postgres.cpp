#include "postgres.hpp"

#include <charconv>
#include <cstdlib>

#include "signwright/lexicon/lexicon_store.hpp"

namespace signwright::lexicon {

namespace {

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// libpq's messages end with a newline and may run over several lines; the first line says it.
std::string firstLine(const char* message) {
  std::string text = message != nullptr ? message : "";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

bool isPostgresLocation(std::string_view location) {
  return startsWith(location, "postgresql://") || startsWith(location, "postgres://");
}

// postgresql://user:secret@host/db -> postgresql://user@host/db
std::string redactedLocation(std::string_view location) {
  std::string text(location);
  if (!isPostgresLocation(text)) return text;
  // A password given as a query parameter.
  for (std::size_t p = text.find("password="); p != std::string::npos;
       p = text.find("password=", p)) {
    if (p == 0 || (text[p - 1] != '?' && text[p - 1] != '&')) {
      ++p;
      continue;
    }
    const std::size_t end = text.find('&', p);
    text.erase(p, end == std::string::npos ? std::string::npos : end - p + 1);
    if (!text.empty() && (text.back() == '&' || text.back() == '?')) text.pop_back();
  }
  const std::size_t start = text.find("://") + 3;
  const std::size_t at = text.find('@', start);
  const std::size_t slash = text.find_first_of("/?", start);
  if (at == std::string::npos || (slash != std::string::npos && slash < at)) return text;
  const std::size_t colon = text.find(':', start);
  if (colon != std::string::npos && colon < at) text.erase(colon, at - colon);
  return text;
}

bool holdsPassword(std::string_view location) {
  return isPostgresLocation(location) && redactedLocation(location) != location;
}

namespace pg {

std::int64_t Rows::integer(int row, int column) const {
  const char* value = PQgetvalue(result_.get(), row, column);
  std::int64_t out = 0;
  std::from_chars(value, value + PQgetlength(result_.get(), row, column), out);
  return out;
}

double Rows::real(int row, int column) const {
  return std::strtod(PQgetvalue(result_.get(), row, column), nullptr);
}

std::int64_t Rows::affected() const {
  const char* tuples = PQcmdTuples(result_.get());
  return tuples == nullptr || *tuples == '\0' ? 0 : std::strtoll(tuples, nullptr, 10);
}

Connection Connection::open(const std::string& uri) {
  PGconn* conn = PQconnectdb(uri.c_str());
  if (conn == nullptr) throw PgError("out of memory", "");
  Connection connection(conn);
  if (PQstatus(conn) != CONNECTION_OK) {
    throw PgError("cannot connect: " + firstLine(PQerrorMessage(conn)), "08001");
  }
  connection.script("SET client_min_messages = warning");
  return connection;
}

void Connection::check(PGresult* result, std::string_view sql) {
  const ExecStatusType status = PQresultStatus(result);
  if (status == PGRES_COMMAND_OK || status == PGRES_TUPLES_OK || status == PGRES_COPY_IN) return;
  std::string state;
  if (const char* code = PQresultErrorField(result, PG_DIAG_SQLSTATE)) state = code;
  std::string message = firstLine(PQresultErrorMessage(result));
  if (startsWith(message, "ERROR:  ")) message.erase(0, 8);
  PQclear(result);
  (void)sql;
  throw PgError(message.empty() ? firstLine(PQerrorMessage(conn_.get())) : message, state);
}

Rows Connection::exec(std::string_view sql, const std::vector<Param>& params) {
  std::vector<const char*> values;
  values.reserve(params.size());
  for (const Param& p : params) values.push_back(p ? p->c_str() : nullptr);
  const std::string text(sql);
  PGresult* result = PQexecParams(conn_.get(), text.c_str(), static_cast<int>(params.size()),
                                  nullptr, values.data(), nullptr, nullptr, 0);
  check(result, sql);
  return Rows(result);
}

void Connection::script(std::string_view sql) {
  const std::string text(sql);
  PGresult* result = PQexec(conn_.get(), text.c_str());
  check(result, sql);
  PQclear(result);
}

void Connection::copy(std::string_view copySql, std::string_view data) {
  const std::string text(copySql);
  PGresult* start = PQexec(conn_.get(), text.c_str());
  check(start, copySql);
  PQclear(start);
  constexpr std::size_t kChunk = 1 << 20;
  for (std::size_t at = 0; at < data.size(); at += kChunk) {
    const std::size_t size = std::min(kChunk, data.size() - at);
    if (PQputCopyData(conn_.get(), data.data() + at, static_cast<int>(size)) != 1) {
      throw PgError("COPY failed: " + firstLine(PQerrorMessage(conn_.get())), "");
    }
  }
  if (PQputCopyEnd(conn_.get(), nullptr) != 1) {
    throw PgError("COPY failed: " + firstLine(PQerrorMessage(conn_.get())), "");
  }
  while (PGresult* result = PQgetResult(conn_.get())) {
    const ExecStatusType status = PQresultStatus(result);
    if (status == PGRES_COPY_IN) {
      PQclear(result);
      continue;
    }
    check(result, copySql);
    PQclear(result);
  }
}

std::string Connection::user() {
  return exec("SELECT session_user").text(0, 0);
}

Transaction::Transaction(Connection& connection, std::string_view begin) : connection_(connection) {
  connection_.script(begin);
}

Transaction::~Transaction() {
  if (done_) return;
  try {
    connection_.script("ROLLBACK");
  } catch (const PgError&) {  // the connection is gone: the server rolled back
  }
}

void Transaction::commit() {
  connection_.script("COMMIT");
  done_ = true;
}

void appendCopyField(std::string& row, std::string_view value) {
  for (char c : value) {
    switch (c) {
      case '\\':
        row += "\\\\";
        break;
      case '\t':
        row += "\\t";
        break;
      case '\n':
        row += "\\n";
        break;
      case '\r':
        row += "\\r";
        break;
      default:
        row += c;
    }
  }
}

std::string arrayLiteral(const std::vector<std::string>& values) {
  std::string out = "{";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    out += '"';
    for (char c : values[i]) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    out += '"';
  }
  return out + "}";
}

}  // namespace pg
}  // namespace signwright::lexicon
