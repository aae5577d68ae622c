#pragma once

#include <string>
#include <string_view>

namespace gazed {

/// True for a dotted-quad IPv4 address such as "127.0.0.1".
bool IsIpv4Address(std::string_view text);

/// Splits "HOST:PORT" (PORT 1..65535, HOST non-empty). Either output may be null.
/// On failure returns false and says why in `error` ("a HOST:PORT address ...").
bool ParseHostPort(std::string_view text, std::string* host, int* port, std::string* error);

}  // namespace gazed
