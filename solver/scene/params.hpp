// Typed, range-checked reading of one YAML mapping. Every key read is remembered;
// `finish()` rejects the keys nobody asked for, naming the file and the full key path.
#pragma once
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace hydem {

class Params {
 public:
  Params(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  // Number in [lo, hi] (open ends when the flags say so).
  double number(const std::string& key, double fallback, double lo, double hi, bool lo_open = false,
                bool hi_open = false);
  double required_number(const std::string& key, double lo, double hi, bool lo_open = false,
                         bool hi_open = false);
  long integer(const std::string& key, long fallback, long lo, long hi);
  bool flag(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  std::vector<std::vector<double>> matrix(const std::string& key, int rows, int cols);
  std::vector<std::string> texts(const std::string& key);  // a list of strings (empty if absent)
  Params child(const std::string& key);  // a nested mapping (empty if absent)
  std::vector<std::string> keys() const;  // in file order

  void finish() const;
  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
  double parse_number(const YAML::Node& n, const std::string& key) const;
};

std::string describe_range(double lo, double hi, bool lo_open, bool hi_open);

}  // namespace hydem
