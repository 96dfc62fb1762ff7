// The shared lexicon's migrations (docs/lexicon.md, "A shared lexicon on PostgreSQL").

#include "postgres_schema.hpp"

namespace signwright::lexicon::pg {

namespace {

// 1: the entries, their links, autocomplete candidates, sign languages and calibrations.
// Every entry is one row of `entry`: its kind, name (or gloss) and language, the entry as the
// signwright.lexicon/1 interchange writes it, and what search, autocomplete and location queries
// need. Names and folded texts compare byte by byte (COLLATE "C"), so that a prefix is a range
// of the index.
constexpr std::string_view kEntries = R"sql(
CREATE TABLE lexicon.sign_language (
  code text PRIMARY KEY CHECK (code ~ '^[a-z]{3}$'),
  name text NOT NULL
);
CREATE TABLE lexicon.entry (
  id bigserial PRIMARY KEY,
  kind smallint NOT NULL CHECK (kind BETWEEN 1 AND 5),
  name text COLLATE "C" NOT NULL CHECK (name <> ''),
  language text NOT NULL DEFAULT '',
  document text NOT NULL,
  review text NOT NULL DEFAULT 'approximation' CHECK (review IN ('approximation', 'reviewed')),
  uses bigint NOT NULL DEFAULT 0,
  location_key integer CHECK (location_key BETWEEN 0 AND 6560),
  gloss_text text NOT NULL DEFAULT '',
  keyword_text text NOT NULL DEFAULT '',
  related_text text NOT NULL DEFAULT '',
  notation_text text NOT NULL DEFAULT '',
  search tsvector GENERATED ALWAYS AS (
    setweight(to_tsvector('simple', gloss_text), 'A') ||
    setweight(to_tsvector('simple', keyword_text), 'B') ||
    setweight(to_tsvector('simple', notation_text), 'C') ||
    setweight(to_tsvector('simple', related_text), 'D')) STORED,
  UNIQUE (kind, language, name)
);
CREATE INDEX entry_search ON lexicon.entry USING gin (search) WHERE kind = 5;
CREATE INDEX entry_by_location ON lexicon.entry (location_key, name) WHERE kind = 2;
CREATE TABLE lexicon.sign_link (
  sign_id bigint NOT NULL REFERENCES lexicon.entry ON DELETE CASCADE,
  position integer NOT NULL,
  target_id bigint NOT NULL REFERENCES lexicon.entry ON DELETE CASCADE,
  relation smallint NOT NULL CHECK (relation BETWEEN 1 AND 5),
  PRIMARY KEY (sign_id, position)
);
CREATE INDEX sign_link_by_target ON lexicon.sign_link (target_id);
CREATE TABLE lexicon.completion (
  id bigserial PRIMARY KEY,
  folded text COLLATE "C" NOT NULL,
  entry_kind smallint NOT NULL,
  language text NOT NULL,
  source text NOT NULL CHECK (source IN ('gloss', 'keyword', 'notation', 'name')),
  system text NOT NULL,
  text text NOT NULL,
  entries bigint NOT NULL CHECK (entries > 0),
  entry_xor bigint NOT NULL,
  weight_sum double precision NOT NULL,
  uses bigint NOT NULL DEFAULT 0,
  UNIQUE (folded, entry_kind, language, source, system)
);
CREATE INDEX completion_by_first ON lexicon.completion
  (left(folded, 1), (weight_sum / entries + uses) DESC, id);
CREATE INDEX completion_by_first_two ON lexicon.completion
  (left(folded, 2), (weight_sum / entries + uses) DESC, id);
CREATE TABLE lexicon.calibration (
  "user" text NOT NULL CHECK ("user" <> ''),
  device text NOT NULL CHECK (device <> ''),
  profile text NOT NULL,
  updated text NOT NULL,
  PRIMARY KEY ("user", device)
);
)sql";

// 2: revisions and the audit log. Triggers keep both, so that no client can skip them: every
// change of an entry's content, name or review raises its revision and records who (the login
// role, session_user) and when; every addition, change and removal is a line of the audit log.
constexpr std::string_view kRevisions = R"sql(
ALTER TABLE lexicon.entry
  ADD COLUMN revision bigint NOT NULL DEFAULT 1,
  ADD COLUMN changed_by text NOT NULL DEFAULT session_user,
  ADD COLUMN changed_at timestamptz NOT NULL DEFAULT clock_timestamp();
CREATE TABLE lexicon.audit (
  id bigserial PRIMARY KEY,
  entry_id bigint NOT NULL,
  kind smallint NOT NULL,
  name text COLLATE "C" NOT NULL,
  language text NOT NULL,
  action text NOT NULL CHECK (action IN ('added', 'changed', 'reviewed', 'removed')),
  revision bigint NOT NULL,
  by text NOT NULL,
  at timestamptz NOT NULL
);
CREATE INDEX audit_by_entry ON lexicon.audit (entry_id, id);
CREATE INDEX audit_by_name ON lexicon.audit (kind, language, name, id);
CREATE FUNCTION lexicon.entry_revise() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF TG_OP = 'INSERT' THEN
    NEW.revision := 1;
    NEW.changed_by := session_user;
    NEW.changed_at := clock_timestamp();
  ELSIF NEW.document IS DISTINCT FROM OLD.document OR NEW.name IS DISTINCT FROM OLD.name
        OR NEW.language IS DISTINCT FROM OLD.language OR NEW.review IS DISTINCT FROM OLD.review THEN
    NEW.revision := OLD.revision + 1;
    NEW.changed_by := session_user;
    NEW.changed_at := clock_timestamp();
  ELSE
    NEW.revision := OLD.revision;
    NEW.changed_by := OLD.changed_by;
    NEW.changed_at := OLD.changed_at;
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER entry_revise BEFORE INSERT OR UPDATE ON lexicon.entry
  FOR EACH ROW EXECUTE FUNCTION lexicon.entry_revise();
CREATE FUNCTION lexicon.entry_audit() RETURNS trigger LANGUAGE plpgsql SECURITY DEFINER
  SET search_path = lexicon, pg_temp AS $$
BEGIN
  IF TG_OP = 'DELETE' THEN
    INSERT INTO lexicon.audit (entry_id, kind, name, language, action, revision, by, at)
    VALUES (OLD.id, OLD.kind, OLD.name, OLD.language, 'removed', OLD.revision + 1, session_user,
            clock_timestamp());
    RETURN OLD;
  ELSIF TG_OP = 'INSERT' THEN
    INSERT INTO lexicon.audit (entry_id, kind, name, language, action, revision, by, at)
    VALUES (NEW.id, NEW.kind, NEW.name, NEW.language, 'added', NEW.revision, NEW.changed_by,
            NEW.changed_at);
  ELSIF NEW.revision <> OLD.revision THEN
    INSERT INTO lexicon.audit (entry_id, kind, name, language, action, revision, by, at)
    VALUES (NEW.id, NEW.kind, NEW.name, NEW.language,
            CASE WHEN NEW.document = OLD.document AND NEW.name = OLD.name
                      AND NEW.review <> OLD.review AND NEW.review = 'reviewed'
                 THEN 'reviewed' ELSE 'changed' END,
            NEW.revision, NEW.changed_by, NEW.changed_at);
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER entry_audit AFTER INSERT OR UPDATE OR DELETE ON lexicon.entry
  FOR EACH ROW EXECUTE FUNCTION lexicon.entry_audit();
)sql";

// 3: roles. Viewers read; editors add, change and remove entries (an entry they write is an
// approximation again); reviewers read and mark signs reviewed, nothing else (row-level security
// on entry, and UPDATE of the review column only). The roles are the cluster's: an
// administrator grants them to people (GRANT signwright_editor TO alice).
constexpr std::string_view kRoles = R"sql(
DO $$
BEGIN
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'signwright_viewer') THEN
    CREATE ROLE signwright_viewer NOLOGIN;
  END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'signwright_editor') THEN
    CREATE ROLE signwright_editor NOLOGIN;
  END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'signwright_reviewer') THEN
    CREATE ROLE signwright_reviewer NOLOGIN;
  END IF;
END $$;
GRANT USAGE ON SCHEMA lexicon TO signwright_viewer, signwright_editor, signwright_reviewer;
GRANT SELECT ON ALL TABLES IN SCHEMA lexicon
  TO signwright_viewer, signwright_editor, signwright_reviewer;
GRANT INSERT, UPDATE, DELETE ON lexicon.entry, lexicon.sign_link, lexicon.completion,
  lexicon.sign_language, lexicon.calibration TO signwright_editor;
GRANT USAGE ON ALL SEQUENCES IN SCHEMA lexicon TO signwright_editor;
GRANT UPDATE (review) ON lexicon.entry TO signwright_reviewer;
ALTER TABLE lexicon.entry ENABLE ROW LEVEL SECURITY;
CREATE POLICY entry_read ON lexicon.entry FOR SELECT USING (true);
CREATE POLICY entry_add ON lexicon.entry FOR INSERT TO signwright_editor
  WITH CHECK (review = 'approximation');
CREATE POLICY entry_edit ON lexicon.entry FOR UPDATE TO signwright_editor
  USING (true) WITH CHECK (true);
CREATE POLICY entry_remove ON lexicon.entry FOR DELETE TO signwright_editor USING (true);
CREATE POLICY entry_review ON lexicon.entry FOR UPDATE TO signwright_reviewer
  USING (kind = 5) WITH CHECK (review = 'reviewed');
CREATE FUNCTION lexicon.may_review() RETURNS boolean LANGUAGE sql STABLE AS $$
  SELECT pg_has_role(session_user, 'signwright_reviewer', 'MEMBER')
      OR pg_has_role(session_user, (SELECT relowner FROM pg_class
                                    WHERE oid = 'lexicon.entry'::regclass), 'MEMBER')
$$;
CREATE FUNCTION lexicon.entry_review_check() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF NEW.review = 'reviewed' AND OLD.review <> 'reviewed' AND NOT lexicon.may_review() THEN
    RAISE EXCEPTION 'only a reviewer marks an entry reviewed' USING ERRCODE = '42501';
  END IF;
  -- A change of what an entry says makes it an approximation again, unless a reviewer marks it
  -- reviewed with the change.
  IF (NEW.document IS DISTINCT FROM OLD.document OR NEW.name IS DISTINCT FROM OLD.name)
     AND NOT (NEW.review = 'reviewed' AND lexicon.may_review()) THEN
    NEW.review := 'approximation';
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER entry_review_check BEFORE UPDATE ON lexicon.entry
  FOR EACH ROW EXECUTE FUNCTION lexicon.entry_review_check();
)sql";

}  // namespace

const std::vector<Migration>& sharedMigrations() {
  static const std::vector<Migration> migrations{
      {1, "entries, search, autocomplete, locations, calibrations", kEntries},
      {2, "revisions and the audit log", kRevisions},
      {3, "roles and row-level security", kRoles},
  };
  return migrations;
}

}  // namespace signwright::lexicon::pg
