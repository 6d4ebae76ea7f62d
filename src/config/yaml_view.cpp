#include "arclmi/config/yaml_view.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "arclmi/report/input_file.hpp"

namespace arclmi::config {

namespace {

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// User text in a one-line message: control characters (a newline in a block scalar, a NUL that
// yaml-cpp quotes in "unknown escape character: ") become \n, \t, \r or \xNN. Bytes >= 0x80 stay
// (UTF-8). Found by the mission-file fuzzer (fuzz/regressions/mission_file/).
std::string OneLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  return out;
}

// A value quoted from the file, cut to a length a message can carry.
std::string Quoted(std::string_view text) {
  constexpr std::size_t kMaxQuotedChars = 60;
  if (text.size() <= kMaxQuotedChars) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kMaxQuotedChars)) + "...' (" +
         std::to_string(text.size()) + " characters)";
}

std::string Location(const std::string& file, int line, int column) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  if (column > 0) out += ":" + std::to_string(column);
  return out;
}

std::string ComposeMessage(const std::string& file, int line, int column,
                           const std::string& key_path, const std::string& message) {
  std::string out = Location(file, line, column) + ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string key_path,
                         std::string message)
    : std::runtime_error(
          ComposeMessage(OneLine(file), line, column, OneLine(key_path), OneLine(message))),
      file_(OneLine(file)),
      line_(line),
      column_(column),
      key_path_(OneLine(key_path)),
      message_(OneLine(message)) {}

bool Range::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool lo = min_exclusive ? v > min : v >= min;
  const bool hi = max_exclusive ? v < max : v <= max;
  return lo && hi;
}

std::string Range::Describe() const {
  std::string out;
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    out = FormatNumber(min) + (min_exclusive ? " < " : " <= ") + "value" +
          (max_exclusive ? " < " : " <= ") + FormatNumber(max);
  } else if (has_min) {
    out = std::string("value ") + (min_exclusive ? "> " : ">= ") + FormatNumber(min);
  } else if (has_max) {
    out = std::string("value ") + (max_exclusive ? "< " : "<= ") + FormatNumber(max);
  } else {
    out = "a finite number";
  }
  if (!unit.empty()) out += " [" + unit + "]";
  return out;
}

YamlView::YamlView(YAML::Node node, std::shared_ptr<const std::string> source, std::string key_path)
    : node_(std::move(node)), source_(std::move(source)), key_path_(std::move(key_path)) {}

namespace {

// Walks the parser's events (linear in the text: an alias is one event, never expanded) and
// rejects what YAML::Load would silently drop: a repeated key in a mapping (Load keeps the first)
// and a second document (Load reads only the first).
class StrictnessCheck : public YAML::EventHandler {
 public:
  explicit StrictnessCheck(const std::string& source) : source_(source) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw ConfigError(source_, mark.line + 1, mark.column + 1, "",
                        "a second YAML document ('---'); a file holds one document, put "
                        "everything in the first");
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, "~"); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, std::nullopt); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    Node(mark, value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Node(mark, std::nullopt);
    frames_.push_back({false, true, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Node(mark, std::nullopt);
    frames_.push_back({true, true, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool is_map;
    bool expecting_key;
    std::vector<std::pair<std::string, YAML::Mark>> keys;
  };

  // A node begins: in a mapping every other node is a key; scalar keys must be distinct.
  void Node(const YAML::Mark& mark, const std::optional<std::string>& scalar) {
    if (frames_.empty() || !frames_.back().is_map) return;
    Frame& f = frames_.back();
    const bool is_key = f.expecting_key;
    f.expecting_key = !f.expecting_key;
    if (!is_key || !scalar) return;
    for (const auto& [key, first] : f.keys) {
      if (key != *scalar) continue;
      throw ConfigError(source_, mark.line + 1, mark.column + 1, "",
                        "duplicate key " + Quoted(key) + " (first at line " +
                            std::to_string(first.line + 1) + ", column " +
                            std::to_string(first.column + 1) + "); a mapping holds each key once");
    }
    f.keys.emplace_back(*scalar, mark);
  }

  const std::string& source_;
  int documents_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

YamlView YamlView::LoadString(const std::string& text, std::string source_name) {
  auto source = std::make_shared<const std::string>(std::move(source_name));
  YAML::Node root;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      StrictnessCheck check(*source);
      while (parser.HandleNextDocument(check)) {
      }
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(*source, e.mark.is_null() ? 0 : e.mark.line + 1,
                      e.mark.is_null() ? 0 : e.mark.column + 1, "", "malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(*source, 0, 0, "", "the file is empty");
  return YamlView(root, source, "");
}

YamlView YamlView::FromNode(YAML::Node node, std::string source_name) {
  return YamlView(std::move(node), std::make_shared<const std::string>(std::move(source_name)), "");
}

YamlView YamlView::LoadFile(const std::filesystem::path& path) {
  std::string text;
  try {
    text = report::ReadInputFile(path, kMaxYamlFileBytes);
  } catch (const report::InputFileError& e) {
    const bool too_large = e.kind() == report::InputFileError::Kind::kTooLarge;
    throw FileReadError(path.string(), too_large,
                        too_large ? e.reason() : "cannot read the file: " + e.reason());
  }
  return LoadString(text, path.string());
}

FileReadError::FileReadError(std::string file, bool too_large, std::string message)
    : ConfigError(std::move(file), 0, 0, "", std::move(message)), too_large_(too_large) {}

ConfigError YamlView::Error(const std::string& message) const {
  const YAML::Mark mark = node_.Mark();
  const bool known = !mark.is_null() && mark.line >= 0;
  return ConfigError(*source_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, key_path_,
                     message);
}

std::string YamlView::Found() const {
  if (!node_ || node_.IsNull()) return "found nothing (null)";
  if (node_.IsScalar()) return "found " + Quoted(node_.Scalar());
  if (node_.IsSequence()) return "found a list of " + std::to_string(node_.size()) + " items";
  if (node_.IsMap()) return "found a mapping";
  return "found an undefined value";
}

void YamlView::RequireMap() const {
  if (!node_.IsMap()) throw Error("expected a mapping of keys to values, " + Found());
}

void YamlView::CheckKeys(std::initializer_list<std::string_view> allowed) const {
  CheckKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlView::CheckKeys(const std::vector<std::string>& allowed) const {
  RequireMap();
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const YamlView at(kv.first, source_, key_path_.empty() ? key : key_path_ + "." + key);
    std::string msg = "unknown key " + Quoted(key);
    const std::string near = NearestWord(key, allowed);
    if (!near.empty()) msg += "; did you mean '" + near + "'?";
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    msg += " (allowed: " + list + ")";
    throw at.Error(msg);
  }
}

bool YamlView::Has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

YamlView YamlView::Child(std::string_view key) const {
  RequireMap();
  const std::string k(key);
  const std::string path = key_path_.empty() ? k : key_path_ + "." + k;
  YAML::Node child = node_[k];
  if (!child.IsDefined()) {
    ConfigError base = Error("missing required key '" + k + "'");
    throw ConfigError(base.file(), base.line(), base.column(), path,
                      "missing required key '" + k + "'");
  }
  return YamlView(child, source_, path);
}

std::optional<YamlView> YamlView::OptionalChild(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return Child(key);
}

std::vector<YamlView> YamlView::Elements() const {
  if (!node_.IsSequence()) throw Error("expected a list, " + Found());
  std::vector<YamlView> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(YamlView(node_[i], source_, key_path_ + "[" + std::to_string(i) + "]"));
  }
  return out;
}

double YamlView::AsDouble(const Range& range) const {
  if (!node_.IsScalar()) throw Error("expected a number (" + range.Describe() + "), " + Found());
  const std::string& s = node_.Scalar();
  double v = 0.0;
  std::size_t used = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size()) {
    throw Error("expected a number (" + range.Describe() + "), " + Found());
  }
  if (!range.Contains(v))
    throw Error("value " + s + " is out of range; allowed: " + range.Describe());
  return v;
}

long YamlView::AsInt(long min, long max) const {
  const std::string allowed =
      "an integer " + std::to_string(min) + " <= value <= " + std::to_string(max);
  if (!node_.IsScalar()) throw Error("expected " + allowed + ", " + Found());
  const std::string& s = node_.Scalar();
  long v = 0;
  std::size_t used = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size()) throw Error("expected " + allowed + ", " + Found());
  if (v < min || v > max) throw Error("value " + s + " is out of range; allowed: " + allowed);
  return v;
}

bool YamlView::AsBool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  throw Error("expected true or false, " + Found());
}

std::string YamlView::AsString() const {
  if (!node_.IsScalar()) throw Error("expected a text value, " + Found());
  return node_.Scalar();
}

std::string YamlView::AsEnum(std::initializer_list<std::string_view> choices) const {
  return AsEnum(std::vector<std::string>(choices.begin(), choices.end()));
}

std::string YamlView::AsEnum(const std::vector<std::string>& list) const {
  std::string joined;
  for (const auto& c : list) joined += (joined.empty() ? "" : ", ") + c;
  if (!node_.IsScalar()) throw Error("expected one of " + joined + ", " + Found());
  const std::string s = node_.Scalar();
  if (std::find(list.begin(), list.end(), s) != list.end()) return s;
  std::string msg = "unknown value " + Quoted(s);
  const std::string near = NearestWord(s, list);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  throw Error(msg + " (allowed: " + joined + ")");
}

Eigen::VectorXd YamlView::AsVector(std::optional<std::size_t> length, const Range& range) const {
  if (!node_.IsSequence()) {
    throw Error("expected a list of numbers" +
                (length ? " of length " + std::to_string(*length) : std::string()) + ", " +
                Found());
  }
  if (length && node_.size() != *length) {
    throw Error("expected a list of " + std::to_string(*length) + " numbers, " + Found());
  }
  const auto elems = Elements();
  Eigen::VectorXd v(static_cast<Eigen::Index>(elems.size()));
  for (std::size_t i = 0; i < elems.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = elems[i].AsDouble(range);
  return v;
}

Eigen::MatrixXd YamlView::AsMatrix() const {
  if (!node_.IsSequence() || node_.size() == 0) {
    throw Error("expected a matrix as a list of rows, e.g. [[1, 0], [0, 1]], " + Found());
  }
  const auto rows = Elements();
  std::size_t cols = 0;
  std::vector<Eigen::VectorXd> values;
  for (const auto& r : rows) {
    if (!r.node().IsSequence()) {
      throw r.Error("expected a row (a list of numbers), " + r.Found());
    }
    values.push_back(r.AsVector());
    if (values.size() == 1) cols = static_cast<std::size_t>(values.back().size());
    if (static_cast<std::size_t>(values.back().size()) != cols || cols == 0) {
      throw r.Error("row has " + std::to_string(values.back().size()) +
                    " entries, the first row has " + std::to_string(cols));
    }
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < rows.size(); ++i)
    m.row(static_cast<Eigen::Index>(i)) = values[i].transpose();
  return m;
}

double YamlView::Double(std::string_view key, const Range& range) const {
  return Child(key).AsDouble(range);
}

double YamlView::Double(std::string_view key, double fallback, const Range& range) const {
  const auto c = OptionalChild(key);
  return c ? c->AsDouble(range) : fallback;
}

std::string YamlView::String(std::string_view key) const { return Child(key).AsString(); }

std::string YamlView::String(std::string_view key, std::string fallback) const {
  const auto c = OptionalChild(key);
  return c ? c->AsString() : fallback;
}

bool YamlView::Bool(std::string_view key, bool fallback) const {
  const auto c = OptionalChild(key);
  return c ? c->AsBool() : fallback;
}

std::string ShortestNumber(double value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string NearestWord(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Suggest only when the word is recognisably a misspelling (at most a third of it changed).
  if (best.empty() || best_d > std::max<std::size_t>(2, word.size() / 3)) return "";
  return best;
}

}  // namespace arclmi::config
