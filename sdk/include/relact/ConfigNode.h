#pragma once
// The one reader of relact's configuration files (scenario, world, rules, KOMO specs, an
// activity's own YAML): a YAML document as a tree of nodes that know their file, line, column
// and key path, with typed accessors that report every mistake as an InputError worded the same
// way in every kind of file (docs/scenario.md, "Bad input"):
//   FILE:LINE:COLUMN: kernel.rate_hz must be a number, not 'fast'
//   FILE:LINE:COLUMN: world.robot has an unknown key 'qzero' (expected one of: base, ...)
//   FILE:LINE:COLUMN: world.robot needs 'urdf' (the robot's URDF file)
//   FILE:LINE:COLUMN: T must be an integer in [2, 100000], not '1'
// The YAML itself is read by yaml-cpp inside the SDK library; this header needs only the
// standard library.
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "relact/InputError.h"

namespace relact {

class ConfigNode {
 public:
  /// Reads a YAML file. `label` names the whole document in messages ("the scenario"). A
  /// syntax error names its line and column.
  static ConfigNode load(const std::string& file, const std::string& label);
  /// The same for YAML text; `file` names it in messages.
  static ConfigNode parse(const std::string& text, const std::string& file,
                          const std::string& label);
  /// A node of a document already read with yaml-cpp (`YamlNode` is YAML::Node; a template so
  /// that this header does not include yaml-cpp). `path` is its key path in the file.
  template <class YamlNode>
  static ConfigNode fromYaml(const YamlNode& node, const std::string& file,
                             const std::string& path, const std::string& label = "the document");

  ConfigNode();  ///< a missing node

  bool exists() const { return data_ != nullptr; }  ///< present in the file, possibly empty
  explicit operator bool() const { return exists(); }
  bool isNull() const;    ///< present but empty (`key:` or `~`)
  bool isScalar() const;  ///< a number, a string, true/false
  bool isList() const;
  bool isMap() const;
  bool quoted() const;  ///< a scalar written in quotes ('...' or "...")
  std::size_t size() const;  ///< items of a list, entries of a map, else 0

  const std::string& file() const { return *file_; }
  int line() const { return line_; }      ///< 1-based; 0 unknown
  int column() const { return column_; }  ///< 1-based; 0 unknown
  const std::string& path() const { return path_; }  ///< `world.objects[0].pos`; "" at the top
  /// How messages name this node: its path, or the document's label at the top.
  std::string name() const;
  /// The same node named differently in messages (an object by its name, not its index).
  ConfigNode renamed(std::string path) const;

  /// The value at `key`; a missing node (at this map's place, for messages) when absent.
  ConfigNode operator[](const std::string& key) const;
  ConfigNode operator[](std::size_t index) const;
  bool has(const std::string& key) const { return (*this)[key].exists(); }
  /// The items of a list (fails when this is not one).
  std::vector<ConfigNode> items() const;
  /// A list item that is a scalar, as forEachScalarItem shows it.
  struct ScalarItem {
    std::string_view text;  ///< valid during the call
    int line = 0, column = 0;
    bool quoted = false;
  };
  /// Calls `visit(index, item)` for each item of this list in order without building a node
  /// for it: a list of 10^6 facts costs its text, not a node each. Fails when this is not a
  /// list, and at an item that is not a scalar as string() would.
  void forEachScalarItem(
      const std::function<void(std::size_t index, const ScalarItem& item)>& visit) const;
  /// The entries of a map in file order, each key a plain name (fails otherwise).
  std::vector<std::pair<std::string, ConfigNode>> entries() const;

  /// This must be a map whose keys are all in `allowed`: a typo must not fall back to a default.
  void checkKeys(std::initializer_list<const char*> allowed) const;
  void checkKeys(const std::vector<std::string>& allowed) const;
  /// This map must have `key`; `hint` says what it holds: "world.robot needs 'urdf' (hint)".
  void require(const std::string& key, const std::string& hint) const;
  void expectMap() const;
  void expectList() const;

  std::string string() const;          ///< a scalar, possibly empty
  std::string nonEmptyString() const;
  double number() const;               ///< finite: .nan and .inf mean nothing in a setting
  double positive() const;             ///< > 0
  double nonNegative() const;          ///< >= 0
  int integer() const;
  int integer(int min, int max) const;  ///< "must be an integer in [min, max]"
  bool boolean() const;
  /// One of the `allowed` words: "kernel.clock must be 'lockstep' or 'realtime', not 'fast'".
  std::string choice(std::initializer_list<const char*> allowed) const;
  /// A list of numbers, of exactly `size` unless size is npos.
  std::vector<double> numbers(std::size_t size = npos) const;
  /// A string or a list of strings.
  std::vector<std::string> strings() const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// Throws InputError at this node with `message` as given (it should name the node).
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws "<name> must be <expected>, not <what this is>": the wording of every wrong type,
  /// bad value and out-of-range mistake.
  [[noreturn]] void mustBe(const std::string& expected) const;
  /// What this node is, for messages: 'text' (quoted, as written), a list of 3, a map, empty.
  std::string describe() const;

  /// The parsed tree (filled by fromYaml); not for direct use.
  struct Data {
    enum class Kind { Null, Scalar, List, Map } kind = Kind::Null;
    std::string scalar;
    bool quoted = false;
    int line = 0, column = 0;
    std::vector<std::shared_ptr<const Data>> items;  ///< list items, or map keys and values
    /// A list whose items are all scalars (no anchors) is packed instead of `items`: their
    /// texts one after another in `scalar`, each item's end and place here. A node per item
    /// (a shared_ptr, a std::string, a vector) would be ~200 bytes for a 20-byte fact.
    struct PackedScalar {
      std::size_t end;
      int line, column;
      bool quoted;
    };
    std::vector<PackedScalar> packed;
  };

 private:
  ConfigNode(std::shared_ptr<const std::string> file, std::shared_ptr<const std::string> label,
             std::shared_ptr<const Data> data, std::string path, int line, int column);
  ConfigNode child(std::shared_ptr<const Data> data, std::string path) const;
  /// Item `index` of a list, a node made on demand when the list is packed.
  std::shared_ptr<const Data> itemData(std::size_t index) const;
  std::size_t listSize() const;
  int integerIn(int min, int max, const std::string& expected) const;
  template <class YamlNode>
  static std::shared_ptr<const Data> convert(const YamlNode& node, const std::string& file,
                                             int depth, std::size_t& budget);
  [[noreturn]] static void failConversion(const std::string& file, int line, int column,
                                          const std::string& message);

  std::shared_ptr<const std::string> file_;
  std::shared_ptr<const std::string> label_;
  std::shared_ptr<const Data> data_;
  std::string path_;
  int line_ = 0, column_ = 0;
};

template <class YamlNode>
ConfigNode ConfigNode::fromYaml(const YamlNode& node, const std::string& file,
                                const std::string& path, const std::string& label) {
  // Aliases share nodes in yaml-cpp but are copied here: a budget of nodes keeps an alias bomb
  // (or an alias inside its own anchor) from growing without bound.
  std::size_t budget = 250000;
  std::shared_ptr<const Data> data =
      node.IsDefined() ? convert(node, file, 0, budget) : std::shared_ptr<const Data>();
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  const int column = node.Mark().column >= 0 ? node.Mark().column + 1 : 0;
  return ConfigNode(std::make_shared<const std::string>(file),
                    std::make_shared<const std::string>(label), std::move(data), path, line,
                    column);
}

template <class YamlNode>
std::shared_ptr<const ConfigNode::Data> ConfigNode::convert(const YamlNode& node,
                                                            const std::string& file, int depth,
                                                            std::size_t& budget) {
  auto data = std::make_shared<Data>();
  data->line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  data->column = node.Mark().column >= 0 ? node.Mark().column + 1 : 0;
  if (budget == 0 || depth > 1000)
    failConversion(file, data->line, data->column,
                   budget == 0 ? "the document is too large once its aliases are expanded "
                                 "(more than 250000 nodes)"
                               : "YAML nested too deeply (more than 1000 levels through aliases)");
  --budget;
  if (node.IsScalar()) {
    data->kind = Data::Kind::Scalar;
    data->scalar = node.Scalar();
    data->quoted = node.Tag() == "!";  // yaml-cpp tags a quoted scalar "!"
  } else if (node.IsSequence()) {
    data->kind = Data::Kind::List;
    for (auto it = node.begin(); it != node.end(); ++it)
      data->items.push_back(convert(*it, file, depth + 1, budget));
  } else if (node.IsMap()) {
    data->kind = Data::Kind::Map;
    for (auto it = node.begin(); it != node.end(); ++it) {
      data->items.push_back(convert(it->first, file, depth + 1, budget));
      data->items.push_back(convert(it->second, file, depth + 1, budget));
    }
  }
  return data;
}

}  // namespace relact
