#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace gazed {

/// True for a dotted-quad IPv4 address such as "127.0.0.1".
bool IsIpv4Address(std::string_view text);

/// Splits "HOST:PORT" (PORT 1..65535, HOST non-empty). Either output may be null.
/// On failure returns false and says why in `error` ("a HOST:PORT address ...").
bool ParseHostPort(std::string_view text, std::string* host, int* port, std::string* error);

/// Splits a comma-separated list of IPv4 addresses ("10.0.0.2, 10.0.0.3"; empty items
/// are skipped) into `out`. On failure returns false with the item that is not one in `bad`.
bool ParseIpv4List(std::string_view text, std::vector<std::string>* out, std::string* bad);

}  // namespace gazed
