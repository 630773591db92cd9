#include "scene/params.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace hydem {

std::string describe_range(double lo, double hi, bool lo_open, bool hi_open) {
  std::ostringstream s;
  s << (lo_open ? "(" : "[");
  if (std::isinf(lo)) s << "-inf"; else s << lo;
  s << ", ";
  if (std::isinf(hi)) s << "inf"; else s << hi;
  s << (hi_open ? ")" : "]");
  return s.str();
}

Params::Params(YAML::Node node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw input_error(file_, path_, "must be a mapping of key: value");
}

bool Params::has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }

double Params::parse_number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) throw input_error(file_, key_path(key), "must be a number");
  const std::string s = n.Scalar();
  try {
    std::size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
    if (!std::isfinite(v)) throw input_error(file_, key_path(key), "must be finite, got '" + s + "'");
    return v;
  } catch (const std::logic_error&) {
    throw input_error(file_, key_path(key), "must be a number, got '" + s + "'");
  }
}

double Params::number(const std::string& key, double fallback, double lo, double hi, bool lo_open, bool hi_open) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const double v = parse_number(node_[key], key);
  const bool below = lo_open ? v <= lo : v < lo;
  const bool above = hi_open ? v >= hi : v > hi;
  if (below || above) {
    std::ostringstream m;
    m << "value " << v << " out of range (allowed: " << describe_range(lo, hi, lo_open, hi_open) << ")";
    throw input_error(file_, key_path(key), m.str());
  }
  return v;
}

double Params::required_number(const std::string& key, double lo, double hi, bool lo_open, bool hi_open) {
  if (!has(key))
    throw input_error(file_, key_path(key), "is required (allowed: " + describe_range(lo, hi, lo_open, hi_open) + ")");
  return number(key, 0, lo, hi, lo_open, hi_open);
}

long Params::integer(const std::string& key, long fallback, long lo, long hi) {
  const double v = number(key, static_cast<double>(fallback), static_cast<double>(lo), static_cast<double>(hi));
  if (v != std::floor(v)) throw input_error(file_, key_path(key), "must be a whole number");
  return static_cast<long>(v);
}

bool Params::flag(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!has(key)) return fallback;
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    throw input_error(file_, key_path(key), "must be true or false");
  }
}

std::string Params::text(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  used_.insert(key);
  if (!has(key)) return fallback;
  if (!node_[key].IsScalar()) throw input_error(file_, key_path(key), "must be a string");
  const std::string v = node_[key].Scalar();
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == v;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) throw input_error(file_, key_path(key), "'" + v + "' is not allowed (allowed: " + list + ")");
  }
  return v;
}

std::vector<std::vector<double>> Params::matrix(const std::string& key, int rows, int cols) {
  used_.insert(key);
  std::vector<std::vector<double>> m;
  if (!has(key)) return m;
  const YAML::Node n = node_[key];
  const std::string shape = std::to_string(rows) + "x" + std::to_string(cols);
  if (!n.IsSequence() || static_cast<int>(n.size()) != rows)
    throw input_error(file_, key_path(key), "must be a " + shape + " list of lists");
  for (int r = 0; r < rows; ++r) {
    if (!n[r].IsSequence() || static_cast<int>(n[r].size()) != cols)
      throw input_error(file_, key_path(key), "must be a " + shape + " list of lists");
    std::vector<double> row;
    for (int c = 0; c < cols; ++c) row.push_back(parse_number(n[r][c], key));
    m.push_back(row);
  }
  return m;
}

std::vector<std::string> Params::texts(const std::string& key) {
  used_.insert(key);
  std::vector<std::string> out;
  if (!has(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) throw input_error(file_, key_path(key), "must be a list of names, e.g. [hydrate]");
  for (const auto& item : n) {
    if (!item.IsScalar()) throw input_error(file_, key_path(key), "must be a list of names, e.g. [hydrate]");
    out.push_back(item.Scalar());
  }
  return out;
}

Params Params::child(const std::string& key) {
  used_.insert(key);
  return Params(has(key) ? node_[key] : YAML::Node(), file_, key_path(key));
}

std::vector<std::string> Params::keys() const {
  std::vector<std::string> k;
  if (node_ && node_.IsMap())
    for (const auto& kv : node_) k.push_back(kv.first.Scalar());
  return k;
}

void Params::finish() const {
  for (const auto& k : keys())
    if (!used_.count(k)) throw input_error(file_, key_path(k), "unknown key");
}

}  // namespace hydem
