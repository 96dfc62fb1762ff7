#include "sign_model.hpp"

#include <QCoreApplication>

#include <utility>

#include "editor_document.hpp"
#include "gesture_model.hpp"
#include "lexicon_session.hpp"

namespace signwright::editor {

using nlohmann::ordered_json;

namespace {

QString seconds(double value) {
  return QCoreApplication::translate("SignModel", "%1 s").arg(value, 0, 'f', 2);
}

QString quotedName(const std::string& text) {
  return QCoreApplication::translate("SignModel", "\"%1\"").arg(QString::fromStdString(text));
}

PostureSpec inlineSpec(const Posture& posture) {
  PostureSpec spec;
  spec.inlinePosture = posture;
  return spec;
}

}  // namespace

QString wordRelationLabel(lexicon::WordRelation relation) {
  switch (relation) {
    case lexicon::WordRelation::Keyword:
      return QCoreApplication::translate("SignModel", "keyword");
    case lexicon::WordRelation::Synonym:
      return QCoreApplication::translate("SignModel", "synonym");
    case lexicon::WordRelation::Antonym:
      return QCoreApplication::translate("SignModel", "antonym");
    case lexicon::WordRelation::Compound:
      return QCoreApplication::translate("SignModel", "compound");
    case lexicon::WordRelation::Related:
      return QCoreApplication::translate("SignModel", "related");
  }
  return {};
}

SignModel::SignModel(EditorDocument& document, GestureModel& gestures, LexiconSession* session,
                     QObject* parent)
    : QObject(parent), document_(document), gestures_(gestures), session_(session) {
  connect(&document_, &EditorDocument::signChanged, this, [this] {
    timeline_.reset();
    emit changed();
  });
  if (session_ != nullptr) {
    connect(session_, &LexiconSession::changed, this, [this] {
      timeline_.reset();  // a referenced gesture or sign may have changed
      emit changed();
    });
  }
}

const SignDocument& SignModel::sign() const {
  return document_.sign();
}

QString SignModel::gloss() const {
  return QString::fromStdString(sign().gloss);
}

void SignModel::setGloss(const QString& gloss) {
  SignDocument sign = this->sign();
  const std::string text = gloss.trimmed().toStdString();
  if (text == sign.gloss) return;
  sign.gloss = text;
  edit(std::move(sign),
       QCoreApplication::translate("SignModel", "Gloss %1").arg(QString::fromStdString(text)));
}

QString SignModel::language() const {
  return QString::fromStdString(sign().language);
}

void SignModel::setLanguage(const QString& code) {
  SignDocument sign = this->sign();
  const std::string text = code.trimmed().toStdString();
  if (text == sign.language || !lexicon::isLanguageCode(text)) return;
  sign.language = text;
  edit(std::move(sign), QCoreApplication::translate("SignModel", "Sign language %1")
                            .arg(QString::fromStdString(text)));
}

QStringList SignModel::keywords() const {
  QStringList words;
  const auto found = sign().metadata.find("keywords");
  if (found == sign().metadata.end() || !found->is_array()) return words;
  for (const ordered_json& item : *found) {
    if (item.is_string()) words << QString::fromStdString(item.get<std::string>());
    if (item.is_object() && item.contains("word") && item["word"].is_string()) {
      words << QString::fromStdString(item["word"].get<std::string>());
    }
  }
  return words;
}

void SignModel::setKeywords(const QStringList& words) {
  SignDocument sign = this->sign();
  ordered_json list = ordered_json::array();
  QStringList seen;
  for (const QString& word : words) {
    const QString trimmed = word.trimmed();
    if (trimmed.isEmpty() || seen.contains(trimmed, Qt::CaseInsensitive)) continue;
    seen << trimmed;
    list.push_back(trimmed.toStdString());
  }
  if (list.empty())
    sign.metadata.erase("keywords");
  else
    sign.metadata["keywords"] = list;
  if (sign.metadata == this->sign().metadata) return;
  edit(std::move(sign),
       QCoreApplication::translate("SignModel", "Keywords: %1").arg(seen.join(", ")));
}

QString SignModel::signWriting() const {
  const auto found = sign().metadata.find("notations");
  if (found == sign().metadata.end() || !found->is_object()) return {};
  const auto code = found->find("signwriting");
  if (code == found->end() || !code->is_string()) return {};
  return QString::fromStdString(code->get<std::string>());
}

void SignModel::setSignWriting(const QString& text) {
  const std::string code = text.trimmed().toStdString();
  if (code == signWriting().toStdString()) return;
  SignDocument sign = this->sign();
  ordered_json& notations = sign.metadata["notations"];
  if (!notations.is_object()) notations = ordered_json::object();
  if (code.empty()) {
    notations.erase("signwriting");
    if (notations.empty()) sign.metadata.erase("notations");
  } else {
    notations["signwriting"] = code;
  }
  edit(
      std::move(sign),
      QCoreApplication::translate("SignModel", "SignWriting %1").arg(QString::fromStdString(code)));
}

std::vector<RelatedWord> SignModel::relatedWords() const {
  std::vector<RelatedWord> words;
  const auto found = sign().metadata.find("related");
  if (found == sign().metadata.end() || !found->is_array()) return words;
  for (const ordered_json& item : *found) {
    if (!item.is_object() || !item.contains("word") || !item["word"].is_string()) continue;
    RelatedWord word;
    word.word = QString::fromStdString(item["word"].get<std::string>());
    if (item.contains("relation") && item["relation"].is_string()) {
      word.relation = lexicon::parseWordRelation(item["relation"].get<std::string>())
                          .value_or(lexicon::WordRelation::Related);
    }
    words.push_back(word);
  }
  return words;
}

void SignModel::setRelatedWords(const std::vector<RelatedWord>& words) {
  SignDocument sign = this->sign();
  ordered_json list = ordered_json::array();
  QStringList shown;
  for (const RelatedWord& word : words) {
    const QString trimmed = word.word.trimmed();
    if (trimmed.isEmpty() || word.relation == lexicon::WordRelation::Keyword) continue;
    list.push_back({{"word", trimmed.toStdString()},
                    {"relation", std::string(lexicon::wordRelationName(word.relation))}});
    shown << trimmed;
  }
  if (list.empty())
    sign.metadata.erase("related");
  else
    sign.metadata["related"] = list;
  if (sign.metadata == this->sign().metadata) return;
  edit(std::move(sign),
       QCoreApplication::translate("SignModel", "Related words: %1").arg(shown.join(", ")));
}

void SignModel::edit(SignDocument sign, const QString& text) {
  document_.editSign(sign, text);
}

void SignModel::append(SignPart part, const QString& text) {
  SignDocument sign = this->sign();
  sign.parts.push_back(std::move(part));
  edit(std::move(sign), text);
}

void SignModel::addHold(double duration) {
  SignPart part;
  part.kind = SignPartKind::Hold;
  part.duration = duration;
  part.posture = inlineSpec(document_.posture());
  append(std::move(part),
         QCoreApplication::translate("SignModel", "Add a hold of %1").arg(seconds(duration)));
}

void SignModel::addMovement(double duration) {
  SignPart part;
  part.kind = SignPartKind::Movement;
  part.keyframes.push_back({duration, inlineSpec(document_.posture())});
  append(std::move(part),
         QCoreApplication::translate("SignModel", "Add a movement of %1").arg(seconds(duration)));
}

void SignModel::addCurrentGesture() {
  SignPart part;
  part.kind = SignPartKind::Gesture;
  part.gesture = document_.gesture();
  part.label = document_.gesture().name;
  append(std::move(part), QCoreApplication::translate("SignModel", "Add the current gesture"));
}

void SignModel::addLexiconGesture(const QString& name) {
  SignPart part;
  part.kind = SignPartKind::Gesture;
  part.ref = name.toStdString();
  append(std::move(part),
         QCoreApplication::translate("SignModel", "Add the gesture %1").arg(quotedName(part.ref)));
}

void SignModel::addLexiconSign(const QString& gloss, const QString& language) {
  SignPart part;
  part.kind = SignPartKind::Sign;
  part.ref = gloss.toStdString();
  if (language.toStdString() != sign().language) part.language = language.toStdString();
  append(std::move(part), QCoreApplication::translate("SignModel", "Add the sign %1").arg(gloss));
}

void SignModel::removePart(std::size_t index) {
  SignDocument sign = this->sign();
  if (index >= sign.parts.size()) return;
  sign.parts.erase(sign.parts.begin() + static_cast<std::ptrdiff_t>(index));
  edit(std::move(sign), QCoreApplication::translate("SignModel", "Remove part %1").arg(index + 1));
}

void SignModel::movePart(std::size_t from, std::size_t to) {
  SignDocument sign = this->sign();
  if (from >= sign.parts.size() || to >= sign.parts.size() || from == to) return;
  SignPart part = std::move(sign.parts[from]);
  sign.parts.erase(sign.parts.begin() + static_cast<std::ptrdiff_t>(from));
  sign.parts.insert(sign.parts.begin() + static_cast<std::ptrdiff_t>(to), std::move(part));
  edit(std::move(sign),
       QCoreApplication::translate("SignModel", "Move part %1 to %2").arg(from + 1).arg(to + 1));
}

QString SignModel::partSummary(std::size_t index) const {
  if (index >= sign().parts.size()) return {};
  const SignPart& part = sign().parts[index];
  const QString label =
      part.label.empty() ? QString() : QStringLiteral(" ") + quotedName(part.label);
  switch (part.kind) {
    case SignPartKind::Hold:
      return QCoreApplication::translate("SignModel", "Hold%1, %2")
          .arg(label, seconds(part.duration));
    case SignPartKind::Movement:
    case SignPartKind::Part: {
      const double length = part.keyframes.empty() ? 0.0 : part.keyframes.back().time;
      return QCoreApplication::translate("SignModel", "Movement%1 through %2 postures, %3")
          .arg(label)
          .arg(part.keyframes.size())
          .arg(seconds(length));
    }
    case SignPartKind::Gesture:
      if (part.gesture) {
        return QCoreApplication::translate("SignModel", "Gesture%1 with %2 postures, %3")
            .arg(label)
            .arg(part.gesture->keyframes.size())
            .arg(seconds(part.gesture->endTime() - part.gesture->startTime()));
      }
      return QCoreApplication::translate("SignModel", "Gesture %1 from the lexicon")
          .arg(quotedName(part.ref));
    case SignPartKind::Sign:
      return QCoreApplication::translate("SignModel", "Sign %1 (%2)")
          .arg(QString::fromStdString(part.ref),
               QString::fromStdString(part.language.empty() ? sign().language : part.language));
    case SignPartKind::Insert:
      return QCoreApplication::translate("SignModel", "Inserted posture at %1")
          .arg(seconds(part.time));
    case SignPartKind::Modify:
      return QCoreApplication::translate("SignModel", "Modification from %1 to %2")
          .arg(seconds(part.from), seconds(part.to));
  }
  return {};
}

void SignModel::newSign() {
  edit(emptySign(), QCoreApplication::translate("SignModel", "New sign"));
}

const Result<SignTimeline>& SignModel::timeline() const {
  if (!timeline_) {
    if (sign().parts.empty()) {
      timeline_.emplace(Error{
          QCoreApplication::translate("SignModel", "The sign has no parts yet.").toStdString()});
    } else {
      SignDocument named = sign();
      if (named.gloss.empty()) named.gloss = "?";
      timeline_.emplace(flattenSign(named, session_ ? &session_->resolver() : nullptr));
    }
  }
  return *timeline_;
}

QString SignModel::segmentSummary() const {
  const auto& flattened = timeline();
  if (!flattened.ok()) return QString::fromStdString(flattened.error().message);
  QStringList segments;
  for (const Segment& segment : flattened.value().segments) {
    segments << QCoreApplication::translate("SignModel", "%1 %2–%3 s")
                    .arg(segment.type == SegmentType::Hold
                             ? QCoreApplication::translate("SignModel", "H", "hold segment")
                             : QCoreApplication::translate("SignModel", "M", "movement segment"))
                    .arg(segment.start, 0, 'f', 2)
                    .arg(segment.end, 0, 'f', 2);
  }
  return segments.join(QStringLiteral(" · "));
}

Status SignModel::play() {
  const auto& flattened = timeline();
  if (!flattened.ok()) return flattened.error();
  gestures_.playPreview(flattened.value().toGesture());
  return {};
}

lexicon::SignEntry SignModel::entry() const {
  lexicon::SignEntry entry;
  SignDocument stored = sign();
  entry.gloss = stored.gloss;
  entry.language = stored.language;
  for (const QString& word : keywords()) {
    entry.words.push_back({word.toStdString(), lexicon::WordRelation::Keyword, 1.0});
  }
  for (const RelatedWord& word : relatedWords()) {
    entry.words.push_back({word.word.toStdString(), word.relation, 1.0});
  }
  if (const auto notations = stored.metadata.find("notations");
      notations != stored.metadata.end() && notations->is_object()) {
    for (auto it = notations->begin(); it != notations->end(); ++it) {
      if (it.value().is_string())
        entry.notations.push_back({it.key(), it.value().get<std::string>()});
    }
  }
  // The lexicon keeps the words and notations in its own columns; the document carries the parts.
  stored.metadata.erase("keywords");
  stored.metadata.erase("related");
  stored.metadata.erase("notations");
  entry.document = signToJson(stored);
  entry.info.source = "Signwright editor";
  return entry;
}

Status SignModel::saveToLexicon() {
  if (session_ == nullptr) return Error{"no lexicon is open"};
  if (sign().gloss.empty()) {
    return Error{
        QCoreApplication::translate("SignModel", "Give the sign a gloss first.").toStdString()};
  }
  if (!timeline().ok()) return timeline().error();
  return session_->saveSign(document_, entry());
}

std::vector<lexicon::SearchHit> SignModel::search(const QString& query, std::size_t limit) const {
  if (session_ == nullptr || query.trimmed().isEmpty()) return {};
  lexicon::SearchOptions options;
  options.limit = limit;
  auto hits = session_->lexicon().search(query.trimmed().toStdString(), options);
  if (!hits.ok()) {
    session_->reportError(QString::fromStdString(hits.error().message));
    return {};
  }
  return std::move(hits).value();
}

std::vector<lexicon::Completion> SignModel::complete(const QString& prefix,
                                                     std::size_t limit) const {
  if (session_ == nullptr || prefix.trimmed().isEmpty()) return {};
  lexicon::CompletionOptions options;
  options.limit = limit;
  options.kind = lexicon::EntryKind::Sign;
  auto completions = session_->lexicon().complete(prefix.trimmed().toStdString(), options);
  if (!completions.ok()) return {};
  return std::move(completions).value();
}

void SignModel::choose(std::int64_t completionId) {
  if (session_ == nullptr) return;
  if (Status chosen = session_->lexicon().choose(completionId); !chosen) {
    session_->reportError(QString::fromStdString(chosen.error().message));
  }
}

QString SignModel::lexiconSignWriting(std::int64_t signId) const {
  if (session_ == nullptr) return {};
  auto found = session_->lexicon().sign(signId);
  if (!found.ok() || !found.value()) return {};
  for (const lexicon::Notation& notation : found.value()->notations) {
    if (notation.system == "signwriting") return QString::fromStdString(notation.code);
  }
  return {};
}

Status SignModel::openSign(std::int64_t signId) {
  if (session_ == nullptr) return Error{"no lexicon is open"};
  auto found = session_->lexicon().sign(signId);
  if (!found.ok()) return found.error();
  if (!found.value()) return Error{"the lexicon has no sign " + std::to_string(signId)};
  const lexicon::SignEntry& stored = *found.value();
  SignJsonOptions options;
  options.requireFormat = false;
  auto parsed = signFromJson(stored.document, options);
  if (!parsed.ok()) return parsed.error();
  SignDocument sign = std::move(parsed).value();
  ordered_json keywords = ordered_json::array();
  ordered_json related = ordered_json::array();
  for (const lexicon::SignWord& word : stored.words) {
    if (word.relation == lexicon::WordRelation::Keyword) {
      keywords.push_back(word.word);
    } else {
      related.push_back({{"word", word.word},
                         {"relation", std::string(lexicon::wordRelationName(word.relation))}});
    }
  }
  if (!keywords.empty()) sign.metadata["keywords"] = keywords;
  if (!related.empty()) sign.metadata["related"] = related;
  if (!stored.notations.empty()) {
    ordered_json notations = ordered_json::object();
    for (const lexicon::Notation& notation : stored.notations)
      notations[notation.system] = notation.code;
    sign.metadata["notations"] = notations;
  }
  edit(std::move(sign), QCoreApplication::translate("SignModel", "Open the sign %1")
                            .arg(QString::fromStdString(stored.gloss)));
  return {};
}

}  // namespace signwright::editor
