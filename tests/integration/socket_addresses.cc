#include "tests/integration/socket_addresses.h"

#include <dirent.h>
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

namespace gazed::testing {
namespace {

std::set<std::string> SocketInodes(pid_t pid) {
  std::set<std::string> inodes;
  const std::string dir = "/proc/" + std::to_string(pid) + "/fd";
  DIR* fds = opendir(dir.c_str());
  if (fds == nullptr) return inodes;
  while (dirent* entry = readdir(fds)) {
    char target[256] = {};
    const std::string link = dir + "/" + entry->d_name;
    if (readlink(link.c_str(), target, sizeof(target) - 1) > 0 &&
        std::string(target).starts_with("socket:[")) {
      std::string inode(target + 8);
      inode.pop_back();
      inodes.insert(inode);
    }
  }
  closedir(fds);
  return inodes;
}

// /proc/net/{udp,tcp} hold addresses as little-endian hex ("0100007F:1F90");
// the *6 tables as four 32-bit words, the last one the IPv4 address for ::ffff:a.b.c.d.
std::string DottedQuad(const std::string& hex) {
  const auto value = static_cast<uint32_t>(std::stoul(hex.substr(hex.size() - 8), nullptr, 16));
  return std::to_string(value & 0xff) + "." + std::to_string((value >> 8) & 0xff) + "." +
         std::to_string((value >> 16) & 0xff) + "." + std::to_string(value >> 24);
}

}  // namespace

std::vector<SocketAddress> SocketsOf(pid_t pid) {
  const std::set<std::string> inodes = SocketInodes(pid);
  std::vector<SocketAddress> sockets;
  for (const char* table : {"udp", "tcp", "udp6", "tcp6"}) {
    std::ifstream file("/proc/" + std::to_string(pid) + "/net/" + table);
    std::string line;
    std::getline(file, line);  // header
    while (std::getline(file, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
      fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >>
          timeout >> inode;
      if (!inodes.contains(inode)) continue;
      const auto colon = local.find(':');
      const std::string host = local.substr(0, colon);
      if (host.size() == 32 && host.substr(0, 24) != "0000000000000000FFFF0000") continue;
      sockets.push_back({std::string(table).substr(0, 3), DottedQuad(host),
                         std::stoi(local.substr(colon + 1), nullptr, 16),
                         table[0] == 't' && state == "0A"});
    }
  }
  return sockets;
}

}  // namespace gazed::testing
