#include "clients/natural_order.h"

#include <cctype>

namespace gazectl {
namespace {

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The run of digits at the start of `text`, without its leading zeros.
std::string_view Digits(std::string_view text, size_t* length) {
  size_t end = 0;
  while (end < text.size() && IsDigit(text[end])) ++end;
  *length = end;
  size_t start = 0;
  while (start + 1 < end && text[start] == '0') ++start;
  return text.substr(start, end - start);
}

}  // namespace

bool NaturalLess(std::string_view a, std::string_view b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (IsDigit(a[i]) && IsDigit(b[j])) {
      size_t a_length = 0, b_length = 0;
      const std::string_view x = Digits(a.substr(i), &a_length), y = Digits(b.substr(j), &b_length);
      if (x.size() != y.size()) return x.size() < y.size();  // fewer digits: a smaller number
      if (x != y) return x < y;
      i += a_length, j += b_length;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
  return a < b;  // the same but for leading zeros
}

}  // namespace gazectl
