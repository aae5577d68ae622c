#include "service/base/net_address.h"

#include <arpa/inet.h>

#include <charconv>

namespace gazed {

bool IsIpv4Address(std::string_view text) {
  in_addr address{};
  return inet_pton(AF_INET, std::string(text).c_str(), &address) == 1;
}

bool ParseHostPort(std::string_view text, std::string* host, int* port, std::string* error) {
  const auto colon = text.rfind(':');
  int value = 0;
  const char* port_begin = colon == std::string_view::npos ? nullptr : text.data() + colon + 1;
  const char* port_end = text.data() + text.size();
  if (colon == std::string_view::npos || colon == 0 || port_begin == port_end ||
      std::from_chars(port_begin, port_end, value).ptr != port_end || value < 1 ||
      value > 65535) {
    *error = "a HOST:PORT address with a port in [1, 65535], e.g. 127.0.0.1:50051";
    return false;
  }
  if (host != nullptr) *host = std::string(text.substr(0, colon));
  if (port != nullptr) *port = value;
  return true;
}

bool ParseIpv4List(std::string_view text, std::vector<std::string>* out, std::string* bad) {
  std::vector<std::string> items;
  while (!text.empty()) {
    const auto comma = text.find(',');
    std::string_view item = text.substr(0, comma);
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    item = first == std::string_view::npos ? std::string_view() : item.substr(first, last - first + 1);
    if (!item.empty() && !IsIpv4Address(item)) {
      if (bad != nullptr) *bad = item;
      return false;
    }
    if (!item.empty()) items.emplace_back(item);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  *out = std::move(items);
  return true;
}

}  // namespace gazed
