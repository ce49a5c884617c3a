#pragma once
// The parameter block of a fact: `{ tol=.01 PD=[1,1,1,10] name="objA" fast=true }`.
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace relact {

using ParamValue = std::variant<double, std::vector<double>, std::string, bool>;

/// Ordered by key so that printing is deterministic.
class Params {
 public:
  using Map = std::map<std::string, ParamValue, std::less<>>;

  bool empty() const { return values_.empty(); }
  std::size_t size() const { return values_.size(); }
  bool has(std::string_view key) const { return values_.find(key) != values_.end(); }
  void set(std::string key, ParamValue value) { values_[std::move(key)] = std::move(value); }
  void erase(std::string_view key) {
    if (auto it = values_.find(key); it != values_.end()) values_.erase(it);
  }
  const ParamValue* find(std::string_view key) const {
    auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
  }
  const Map& values() const { return values_; }

  std::optional<double> number(std::string_view key) const { return get<double>(key); }
  std::optional<std::string> string(std::string_view key) const { return get<std::string>(key); }
  std::optional<bool> boolean(std::string_view key) const { return get<bool>(key); }
  /// An array; a single number is taken as an array of one.
  std::optional<std::vector<double>> array(std::string_view key) const {
    if (auto* v = find(key)) {
      if (auto* a = std::get_if<std::vector<double>>(v)) return *a;
      if (auto* d = std::get_if<double>(v)) return std::vector<double>{*d};
    }
    return std::nullopt;
  }

  double numberOr(std::string_view key, double fallback) const {
    return number(key).value_or(fallback);
  }
  std::string stringOr(std::string_view key, std::string fallback) const {
    return string(key).value_or(std::move(fallback));
  }

  friend bool operator==(const Params& a, const Params& b) { return a.values_ == b.values_; }
  friend bool operator!=(const Params& a, const Params& b) { return !(a == b); }

 private:
  template <class T>
  std::optional<T> get(std::string_view key) const {
    if (auto* v = find(key))
      if (auto* t = std::get_if<T>(v)) return *t;
    return std::nullopt;
  }
  Map values_;
};

}  // namespace relact
