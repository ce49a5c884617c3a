#include "relact/ConfigNode.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace relact {
namespace {

using Kind = ConfigNode::Data::Kind;
using Data = ConfigNode::Data;

/// 'a', 'b' or 'c'
std::string alternatives(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
    out += "'" + words[i] + "'";
  }
  return out;
}

/// Builds the tree straight from yaml-cpp's parser events: no yaml-cpp node tree first (a
/// scenario with 10^5 facts made one of ~10^5 reference-counted nodes in a std::set, a third of
/// its load time and memory). An alias shares the anchored subtree instead of copying it; what
/// aliases add, counted as if expanded, is bounded, so an alias bomb is refused quickly.
class TreeBuilder : public YAML::EventHandler {
 public:
  explicit TreeBuilder(const std::string& file) : file_(file) {}

  /// The document's top node (a null one for an empty document).
  std::shared_ptr<const Data> root() {
    if (!root_) root_ = std::make_shared<Data>();
    return root_;
  }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    complete({make(mark, Kind::Null), anchor, 1, 1});
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    if (anchor == YAML::NullAnchor && packed(mark, tag, value)) return;
    Open node{make(mark, Kind::Scalar), anchor, 1, 1};
    node.data->scalar = value;
    node.data->quoted = tag == "!";  // yaml-cpp tags a quoted scalar "!"
    complete(std::move(node));
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto found = anchors_.find(anchor);
    // An alias to an anchor still open is one inside its own anchor: an endless tree.
    if (found == anchors_.end()) failAt(mark, kTooDeep);
    const Done& done = found->second;
    aliasNodes_ += done.nodes;
    if (aliasNodes_ > kAliasBudget) failAt(mark, kTooLarge);
    attach(done);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open_.push_back({make(mark, Kind::List), anchor, 1, 1});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open_.push_back({make(mark, Kind::Map), anchor, 1, 1});
  }
  void OnMapEnd() override { close(); }

 private:
  static constexpr std::size_t kAliasBudget = 250000;
  static constexpr std::size_t kMaxHeight = 1001;
  static constexpr const char* kTooDeep =
      "YAML nested too deeply (more than 1000 levels through aliases)";
  static constexpr const char* kTooLarge =
      "the document is too large once its aliases are expanded (more than 250000 nodes)";

  /// A node being built, with its size and height as if its aliases were expanded.
  struct Open {
    std::shared_ptr<Data> data;
    YAML::anchor_t anchor;
    std::size_t nodes, height;
  };
  struct Done {
    std::shared_ptr<const Data> data;
    std::size_t nodes, height;
  };

  static std::shared_ptr<Data> make(const YAML::Mark& mark, Kind kind) {
    auto data = std::make_shared<Data>();
    data->kind = kind;
    data->line = mark.line >= 0 ? mark.line + 1 : 0;
    data->column = mark.column >= 0 ? mark.column + 1 : 0;
    return data;
  }
  [[noreturn]] void failAt(const YAML::Mark& mark, const char* what) const {
    throw InputError(file_, mark.line >= 0 ? mark.line + 1 : 0,
                     mark.column >= 0 ? mark.column + 1 : 0, what);
  }
  /// Appends a scalar to the packed list being built, if one is (see Data::packed).
  bool packed(const YAML::Mark& mark, const std::string& tag, const std::string& value) {
    if (open_.empty()) return false;
    Open& parent = open_.back();
    Data& list = *parent.data;
    if (list.kind != Kind::List || !list.items.empty()) return false;
    list.scalar += value;
    list.packed.push_back({list.scalar.size(), mark.line >= 0 ? mark.line + 1 : 0,
                           mark.column >= 0 ? mark.column + 1 : 0, tag == "!"});
    parent.nodes += 1;
    parent.height = std::max<std::size_t>(parent.height, 2);
    return true;
  }
  /// A packed list that gets an item other than a plain scalar holds nodes from then on.
  static void unpack(Data& list) {
    std::size_t start = 0;
    for (const Data::PackedScalar& item : list.packed) {
      auto data = std::make_shared<Data>();
      data->kind = Kind::Scalar;
      data->scalar = list.scalar.substr(start, item.end - start);
      data->quoted = item.quoted;
      data->line = item.line;
      data->column = item.column;
      list.items.push_back(std::move(data));
      start = item.end;
    }
    list.packed = {};
    list.scalar = {};
  }
  void close() {
    Open node = std::move(open_.back());
    open_.pop_back();
    complete(std::move(node));
  }
  void complete(Open node) {
    if (node.height > kMaxHeight)
      throw InputError(file_, node.data->line, node.data->column, kTooDeep);
    Done done{std::move(node.data), node.nodes, node.height};
    if (node.anchor != YAML::NullAnchor) anchors_[node.anchor] = done;
    attach(done);
  }
  void attach(const Done& done) {
    if (open_.empty()) {
      if (!root_) root_ = std::const_pointer_cast<Data>(done.data);
      return;
    }
    Open& parent = open_.back();
    if (!parent.data->packed.empty()) unpack(*parent.data);
    parent.data->items.push_back(done.data);
    parent.nodes += done.nodes;
    parent.height = std::max(parent.height, done.height + 1);
    if (parent.height > kMaxHeight)
      throw InputError(file_, parent.data->line, parent.data->column, kTooDeep);
  }

  const std::string& file_;
  std::shared_ptr<Data> root_;
  std::vector<Open> open_;
  std::unordered_map<YAML::anchor_t, Done> anchors_;
  std::size_t aliasNodes_ = 0;
};

/// The tree of the first document in `in` (as YAML::Load reads it).
std::shared_ptr<const ConfigNode::Data> readTree(std::istream& in, const std::string& file) {
  TreeBuilder builder(file);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(builder);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp stops at its depth limit with the message "bad file", which misleads.
    throw InputError(file, e.mark.line + 1, e.mark.column + 1,
                     "YAML nested too deeply (more than " + std::to_string(e.depth()) + " levels)");
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  }
  return builder.root();
}

}  // namespace

ConfigNode ConfigNode::load(const std::string& file, const std::string& label) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, 0, "cannot read the file");
  ConfigNode node(std::make_shared<const std::string>(file),
                  std::make_shared<const std::string>(label), readTree(in, file), "", 0, 0);
  // An empty document is an empty top: its place is the file's start.
  if (node.line_ == 0) node.line_ = node.column_ = 1;
  return node;
}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& file,
                             const std::string& label) {
  std::istringstream in(text);
  ConfigNode node(std::make_shared<const std::string>(file),
                  std::make_shared<const std::string>(label), readTree(in, file), "", 0, 0);
  if (node.line_ == 0) node.line_ = node.column_ = 1;
  return node;
}

void ConfigNode::failConversion(const std::string& file, int line, int column,
                                const std::string& message) {
  throw InputError(file, line, column, message);
}

ConfigNode::ConfigNode()
    : file_(std::make_shared<const std::string>()), label_(std::make_shared<const std::string>()) {}

ConfigNode::ConfigNode(std::shared_ptr<const std::string> file,
                       std::shared_ptr<const std::string> label, std::shared_ptr<const Data> data,
                       std::string path, int line, int column)
    : file_(std::move(file)),
      label_(std::move(label)),
      data_(std::move(data)),
      path_(std::move(path)),
      line_(data_ ? data_->line : line),
      column_(data_ ? data_->column : column) {}

ConfigNode ConfigNode::child(std::shared_ptr<const Data> data, std::string path) const {
  // A missing child is reported at its map's place: that is where the key should go.
  return ConfigNode(file_, label_, std::move(data), std::move(path), line_, column_);
}

bool ConfigNode::isNull() const {
  return data_ && data_->kind == Kind::Null;
}
bool ConfigNode::isScalar() const {
  return data_ && data_->kind == Kind::Scalar;
}
bool ConfigNode::isList() const {
  return data_ && data_->kind == Kind::List;
}
bool ConfigNode::isMap() const {
  return data_ && data_->kind == Kind::Map;
}
bool ConfigNode::quoted() const {
  return isScalar() && data_->quoted;
}

std::size_t ConfigNode::listSize() const {
  return data_->packed.empty() ? data_->items.size() : data_->packed.size();
}

std::shared_ptr<const Data> ConfigNode::itemData(std::size_t index) const {
  if (data_->packed.empty()) return data_->items[index];
  const Data::PackedScalar& item = data_->packed[index];
  const std::size_t start = index == 0 ? 0 : data_->packed[index - 1].end;
  auto data = std::make_shared<Data>();
  data->kind = Kind::Scalar;
  data->scalar = data_->scalar.substr(start, item.end - start);
  data->quoted = item.quoted;
  data->line = item.line;
  data->column = item.column;
  return data;
}

std::size_t ConfigNode::size() const {
  if (isList()) return listSize();
  if (isMap()) return data_->items.size() / 2;
  return 0;
}

std::string ConfigNode::name() const {
  return path_.empty() ? *label_ : path_;
}

ConfigNode ConfigNode::renamed(std::string path) const {
  ConfigNode out = *this;
  out.path_ = std::move(path);
  return out;
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  const std::string path = path_.empty() ? key : path_ + "." + key;
  if (isMap())
    for (std::size_t i = 0; i < data_->items.size(); i += 2) {
      const Data& k = *data_->items[i];
      if (k.kind == Kind::Scalar && k.scalar == key) return child(data_->items[i + 1], path);
    }
  return child(nullptr, path);
}

ConfigNode ConfigNode::operator[](std::size_t index) const {
  const std::string path = path_ + "[" + std::to_string(index) + "]";
  return child(isList() && index < listSize() ? itemData(index) : nullptr, path);
}

void ConfigNode::forEachScalarItem(
    const std::function<void(std::size_t, const ScalarItem&)>& visit) const {
  expectList();
  std::size_t start = 0;
  for (std::size_t i = 0; i < data_->packed.size(); ++i) {
    const Data::PackedScalar& item = data_->packed[i];
    visit(i, {std::string_view(data_->scalar).substr(start, item.end - start), item.line,
              item.column, item.quoted});
    start = item.end;
  }
  for (std::size_t i = 0; i < data_->items.size(); ++i) {
    const Data& item = *data_->items[i];
    if (item.kind != Kind::Scalar) (*this)[i].mustBe("a string");
    visit(i, {item.scalar, item.line, item.column, item.quoted});
  }
}

std::vector<ConfigNode> ConfigNode::items() const {
  expectList();
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < listSize(); ++i) out.push_back((*this)[i]);
  return out;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  expectMap();
  std::vector<std::pair<std::string, ConfigNode>> out;
  for (std::size_t i = 0; i < data_->items.size(); i += 2) {
    const ConfigNode key = child(data_->items[i], path_);
    // A list or map as a key (`{ [1, 2]: 3 }`) has no name to report or look up.
    if (!key.isScalar())
      key.fail(name() + " has " + key.describe() + " as a key, not a plain name");
    const std::string text = key.data_->scalar;
    out.emplace_back(text, child(data_->items[i + 1], path_.empty() ? text : path_ + "." + text));
  }
  return out;
}

void ConfigNode::checkKeys(std::initializer_list<const char*> allowed) const {
  checkKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void ConfigNode::checkKeys(const std::vector<std::string>& allowed) const {
  expectMap();
  for (std::size_t i = 0; i < data_->items.size(); i += 2) {
    const ConfigNode key = child(data_->items[i], path_);
    if (!key.isScalar())
      key.fail(name() + " has " + key.describe() + " as a key, not a plain name");
    const std::string& text = key.data_->scalar;
    if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) continue;
    std::vector<std::string> sorted = allowed;
    std::sort(sorted.begin(), sorted.end());
    std::string list;
    for (const std::string& a : sorted) list += (list.empty() ? "" : ", ") + a;
    key.renamed(path_.empty() ? text : path_ + "." + text)
        .fail(name() + " has an unknown key '" + text + "' (expected one of: " + list + ")");
  }
}

void ConfigNode::require(const std::string& key, const std::string& hint) const {
  expectMap();
  if (!has(key)) fail(name() + " needs '" + key + "' (" + hint + ")");
}

void ConfigNode::expectMap() const {
  if (!isMap()) mustBe("a map");
}

void ConfigNode::expectList() const {
  if (!isList()) mustBe("a list");
}

std::string ConfigNode::string() const {
  if (!isScalar()) mustBe("a string");
  return data_->scalar;
}

std::string ConfigNode::nonEmptyString() const {
  if (!isScalar() || data_->scalar.empty()) mustBe("a non-empty string");
  return data_->scalar;
}

double ConfigNode::number() const {
  if (!isScalar()) mustBe("a number");
  double value = 0;
  // yaml-cpp converts a scalar by its text alone: the same spellings as everywhere (.inf, 1e3).
  if (!YAML::convert<double>::decode(YAML::Node(data_->scalar), value)) mustBe("a number");
  if (!std::isfinite(value)) mustBe("a finite number");
  return value;
}

double ConfigNode::positive() const {
  const double value = number();
  if (!(value > 0)) mustBe("positive");
  return value;
}

double ConfigNode::nonNegative() const {
  const double value = number();
  if (!(value >= 0)) mustBe("zero or positive");
  return value;
}

int ConfigNode::integer() const {
  return integerIn(std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), "an integer");
}

int ConfigNode::integer(int min, int max) const {
  return integerIn(min, max,
                   "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
}

int ConfigNode::integerIn(int min, int max, const std::string& expected) const {
  if (!isScalar()) mustBe(expected);
  double value = 0;
  if (!YAML::convert<double>::decode(YAML::Node(data_->scalar), value)) mustBe(expected);
  // Range first: converting a double outside int's range is undefined behaviour.
  if (!(value >= min && value <= max) || value != std::floor(value)) mustBe(expected);
  return static_cast<int>(value);
}

bool ConfigNode::boolean() const {
  bool value = false;
  if (!isScalar() || !YAML::convert<bool>::decode(YAML::Node(data_->scalar), value))
    mustBe("true or false");
  return value;
}

std::string ConfigNode::choice(std::initializer_list<const char*> allowed) const {
  const std::vector<std::string> words(allowed.begin(), allowed.end());
  if (!isScalar()) mustBe(alternatives(words));
  if (std::find(words.begin(), words.end(), data_->scalar) == words.end())
    mustBe(alternatives(words));
  return data_->scalar;
}

std::vector<double> ConfigNode::numbers(std::size_t count) const {
  const std::string expected =
      count == npos ? "a list of numbers" : "a list of " + std::to_string(count) + " numbers";
  if (!isList() || (count != npos && size() != count)) mustBe(expected);
  std::vector<double> out;
  for (const ConfigNode& item : items()) out.push_back(item.number());
  return out;
}

std::vector<std::string> ConfigNode::strings() const {
  if (isScalar()) return {data_->scalar};
  if (!isList()) mustBe("a string or a list of strings");
  std::vector<std::string> out;
  for (const ConfigNode& item : items()) out.push_back(item.string());
  return out;
}

void ConfigNode::fail(const std::string& message) const {
  throw InputError(*file_, line_, column_, message, path_);
}

void ConfigNode::mustBe(const std::string& expected) const {
  fail(name() + " must be " + expected + ", not " + describe());
}

std::string ConfigNode::describe() const {
  if (!data_) return "missing";
  switch (data_->kind) {
    case Kind::Null:
      return "empty";
    case Kind::Scalar:
      return "'" + data_->scalar + "'";
    case Kind::List:
      return size() == 0 ? "an empty list" : "a list of " + std::to_string(size());
    case Kind::Map:
      return data_->items.empty() ? "an empty map" : "a map";
  }
  return "";
}

}  // namespace relact
