// Numbers in messages and generated --set overrides: shortest text that reads back as
// the same double (17 significant digits at most).
#pragma once
#include <sstream>
#include <string>

namespace hydem {

inline std::string exact_number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace hydem
