#pragma once

#include <string_view>

namespace gazectl {

/// Orders text with runs of digits compared as numbers: target-2 before target-10,
/// which comes before target-100. Otherwise character by character.
bool NaturalLess(std::string_view a, std::string_view b);

}  // namespace gazectl
