#include "core/result.h"

namespace shadecheck {

std::string At(const SourcePos& where, std::string_view message) {
  std::string out = where.path;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  }
  out += ": ";
  out += message;
  return out;
}

}  // namespace shadecheck
