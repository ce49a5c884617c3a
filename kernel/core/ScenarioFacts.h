#pragma once
// A scenario's initial facts (`facts:` in docs/scenario.md), held as their text in the original
// format, not as Fact objects: 10^6 facts cost their ~20 bytes of text each instead of a Fact
// (96 bytes and a block of symbol strings), and the kernel interns them straight into its state
// with applyFactText. The text was read whole when the scenario was loaded, so it holds no
// mistakes.
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "relational/Fact.h"
#include "relational/FactParser.h"
#include "relational/RelationalState.h"

namespace relact::internal {

class ScenarioFacts {
 public:
  ScenarioFacts() = default;
  ScenarioFacts(std::initializer_list<Fact> facts) : ScenarioFacts(std::vector<Fact>(facts)) {}
  ScenarioFacts(const std::vector<Fact>& facts);  // NOLINT: a list of facts is a fact list

  /// Appends a fact text already known to be good: `count` facts in the original format
  /// (docs/facts-and-rules.md). `comments`: '#' starts a comment in it, as in a fact file;
  /// false for a text read as parseFact reads one fact, where '#' is an ordinary character.
  void appendText(std::string_view text, std::size_t count, bool comments);
  /// Appends one fact.
  void append(const Fact& fact);

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { *this = ScenarioFacts(); }

  /// Applies every fact to `state` in order, as RelationalState::apply of each would.
  void applyTo(RelationalState& state) const;

  /// The facts one by one, each parsed when it is reached (a reference valid until the next).
  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = Fact;
    using difference_type = std::ptrdiff_t;
    using pointer = const Fact*;
    using reference = const Fact&;

    const Fact& operator*() const { return fact_; }
    const Fact* operator->() const { return &fact_; }
    Iterator& operator++();
    bool operator==(const Iterator& other) const { return index_ == other.index_; }
    bool operator!=(const Iterator& other) const { return index_ != other.index_; }

   private:
    friend class ScenarioFacts;
    Iterator(const ScenarioFacts& facts, std::size_t index);
    void openSegment(std::size_t segment);
    void read();

    const ScenarioFacts* facts_;
    std::size_t index_;
    std::size_t segment_ = 0;
    std::size_t leftInSegment_ = 0;
    FactParser parser_;
    Fact fact_;
  };
  Iterator begin() const { return Iterator(*this, 0); }
  Iterator end() const { return Iterator(*this, size_); }

  /// Fact `index` (parses the facts before it: for tests and messages, not for loops).
  Fact operator[](std::size_t index) const;
  std::vector<Fact> toVector() const { return {begin(), end()}; }

 private:
  /// A run of the text whose facts are read alike; appends with the same reading extend it.
  struct Segment {
    std::size_t end;    ///< in text_
    std::size_t count;  ///< facts in it
    bool comments;
  };

  std::string text_;
  std::vector<Segment> segments_;
  std::size_t size_ = 0;
};

}  // namespace relact::internal
