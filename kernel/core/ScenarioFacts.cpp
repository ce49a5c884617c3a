#include "core/ScenarioFacts.h"

#include <stdexcept>

#include "relational/FactFileLoader.h"

namespace relact::internal {

namespace {
/// The name the facts go by if the state refuses one (they parsed when the scenario was read).
const std::string kSource = "the scenario's facts";
/// Facts applied at a time: applyFactText keeps the ids of all it reads (24 bytes a fact).
constexpr std::size_t kChunk = 1 << 16;
/// A text this long (some 4 x 10^5 facts) goes in by chunks: its symbols are interned twice,
/// but at 10^6 facts 24 MB of ids less sit next to the state while it grows.
constexpr std::size_t kChunkedText = std::size_t(8) << 20;

/// applyFactText of a large text in chunks, the index sized once for all of its symbols.
void applyInChunks(RelationalState& state, std::string_view text) {
  if (text.size() < kChunkedText) {  // the id list costs less than the second interning
    applyFactText(state, text, kSource);
    return;
  }
  const std::size_t symbolsBefore = state.symbols().size();
  std::vector<std::size_t> starts;
  {
    FactParser parser(text, std::string());
    std::vector<std::string_view> symbols;
    std::size_t count = 0;
    for (parser.skipSpace(); !parser.atEnd(); parser.skipSpace(), ++count) {
      if (count % kChunk == 0) starts.push_back(parser.position());
      Fact extras;
      parser.readFactParts(symbols, extras);
      for (std::string_view symbol : symbols) state.intern(symbol);
    }
  }
  state.reserveBuckets(state.symbols().size() - symbolsBefore);
  starts.push_back(text.size());
  for (std::size_t i = 0; i + 1 < starts.size(); ++i)
    applyFactText(state, text.substr(starts[i], starts[i + 1] - starts[i]), kSource);
}
}  // namespace

ScenarioFacts::ScenarioFacts(const std::vector<Fact>& facts) {
  for (const Fact& fact : facts) append(fact);
}

void ScenarioFacts::appendText(std::string_view text, std::size_t count, bool comments) {
  if (count == 0) return;
  text_.append(text);
  text_ += '\n';  // the next fact starts on a line of its own
  if (!segments_.empty() && segments_.back().comments == comments) {
    segments_.back().end = text_.size();
    segments_.back().count += count;
  } else {
    segments_.push_back({text_.size(), count, comments});
  }
  size_ += count;
}

void ScenarioFacts::append(const Fact& fact) {
  const std::string text = toString(fact);
  appendText(text, 1, text.find('#') == std::string::npos);
}

void ScenarioFacts::applyTo(RelationalState& state) const {
  std::size_t start = 0;
  for (const Segment& segment : segments_) {
    const std::string_view text = std::string_view(text_).substr(start, segment.end - start);
    if (segment.comments) {
      applyInChunks(state, text);
    } else {
      FactParser parser(text, kSource);
      parser.setComments(false);
      for (parser.skipSpace(); !parser.atEnd(); parser.skipSpace()) state.apply(parser.readFact());
    }
    start = segment.end;
  }
}

Fact ScenarioFacts::operator[](std::size_t index) const {
  Iterator it = begin();
  for (std::size_t i = 0; i < index && it != end(); ++i) ++it;
  if (it == end()) throw std::out_of_range("ScenarioFacts: no fact " + std::to_string(index));
  return *it;
}

ScenarioFacts::Iterator::Iterator(const ScenarioFacts& facts, std::size_t index)
    : facts_(&facts), index_(index), parser_(std::string_view(), std::string()) {
  if (index_ >= facts_->size_) return;
  openSegment(0);
  read();
}

void ScenarioFacts::Iterator::openSegment(std::size_t segment) {
  segment_ = segment;
  const std::size_t start = segment == 0 ? 0 : facts_->segments_[segment - 1].end;
  const Segment& s = facts_->segments_[segment];
  parser_ = FactParser(std::string_view(facts_->text_).substr(start, s.end - start), std::string());
  parser_.setComments(s.comments);
  leftInSegment_ = s.count;
}

void ScenarioFacts::Iterator::read() {
  while (leftInSegment_ == 0) openSegment(segment_ + 1);
  fact_ = parser_.readFact();
  --leftInSegment_;
}

ScenarioFacts::Iterator& ScenarioFacts::Iterator::operator++() {
  if (++index_ < facts_->size_) read();
  return *this;
}

}  // namespace relact::internal
