#include "service/dds/dds_participant.h"

#include <sys/statvfs.h>

#include <sstream>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "service/base/config_error.h"
#include "service/base/log.h"
#include "service/base/net_address.h"

namespace gazed {
namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

constexpr uint32_t kSocketBufferBytes = 4u << 20;  // whole frames fit; avoids loss on loopback

// Fast DDS dies of SIGBUS, not an error, when /dev/shm fills up: check the space first.
bool SharedMemoryFits(uint64_t segment_bytes, std::string* why) {
  struct statvfs fs {};
  if (statvfs("/dev/shm", &fs) != 0) {
    *why = "/dev/shm is not available";
    return false;
  }
  const uint64_t free_bytes = static_cast<uint64_t>(fs.f_bavail) * fs.f_frsize;
  if (free_bytes < 2 * segment_bytes) {
    *why = "/dev/shm has " + std::to_string(free_bytes >> 20) + " MiB free, needs " +
           std::to_string((2 * segment_bytes) >> 20) + " MiB (run 'fastdds shm clean')";
    return false;
  }
  return true;
}

Locator_t PeerLocator(const std::string& address) {
  Locator_t locator;
  IPLocator::setIPv4(locator, address);
  return locator;  // port 0: Fast DDS tries the well-known ports of the first participants
}

}  // namespace

bool DdsOptions::IsValid(std::string* error) const {
  std::ostringstream out;
  if (domain < 0 || domain > 232) out << "dds.domain " << domain << " is not in [0, 232]; ";
  if (interface != "any" && !IsIpv4Address(interface)) out << "dds.interface '" << interface << "' is not an IPv4 address or any; ";
  for (const std::string& peer : peers)
    if (!IsIpv4Address(peer)) out << "dds.peers: '" << peer << "' is not an IPv4 address; ";
  if (shm_segment_mib < 1 || shm_segment_mib > 256) out << "dds.shm_segment_mib " << shm_segment_mib << " is not in [1, 256]; ";
  if (name.empty()) out << "the participant's name is empty; ";
  std::string text = out.str();
  if (text.empty()) return true;
  if (error != nullptr) *error = text.substr(0, text.size() - 2);
  return false;
}

DdsParticipant::DdsParticipant(const DdsOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw ConfigError(why);
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(options.name);
  qos.transport().use_builtin_transports = false;

  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = kSocketBufferBytes;
  udp->receiveBufferSize = kSocketBufferBytes;
  const bool local_only = options.interface == "127.0.0.1";
  if (options.interface != "any") {
    udp->interfaceWhiteList.push_back(options.interface);
    if (!local_only) udp->interfaceWhiteList.push_back("127.0.0.1");
  }
  qos.transport().user_transports.push_back(udp);

  auto& builtin = qos.wire_protocol().builtin;
  builtin.initialPeersList.push_back(PeerLocator("127.0.0.1"));
  for (const auto& peer : options.peers) builtin.initialPeersList.push_back(PeerLocator(peer));
  // Announce often at start so a client that just joined matches in well under a second.
  builtin.discovery_config.initial_announcements.count = 10;
  builtin.discovery_config.initial_announcements.period = {0, 50'000'000};
  builtin.discovery_config.leaseDuration_announcementperiod = {1, 0};
  builtin.discovery_config.leaseDuration = {5, 0};

  const uint64_t segment_bytes = static_cast<uint64_t>(options.shm_segment_mib) << 20;
  std::string why_not_shm = "disabled by dds.shared_memory";
  if (options.shared_memory && SharedMemoryFits(segment_bytes, &why_not_shm)) {
    auto shm = std::make_shared<rtps::SharedMemTransportDescriptor>();
    shm->segment_size(static_cast<uint32_t>(segment_bytes));
    qos.transport().user_transports.push_back(shm);
    shared_memory_ = true;
  } else if (options.shared_memory) {
    GAZED_LOG(Warn) << "DDS shared memory off, using UDP only: " << why_not_shm;
  }

  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(options.domain), qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " +
                             std::to_string(options.domain) + " (interface " +
                             options.interface + "): see the Fast DDS messages above");
  }
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  summary_ = "domain " + std::to_string(options.domain) + ", UDPv4 on " + options.interface +
             (options.peers.empty() ? "" : " with " + std::to_string(options.peers.size()) +
                                               " peer(s)") +
             (shared_memory_ ? ", shared memory" : ", no shared memory");
}

DdsParticipant::~DdsParticipant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

}  // namespace gazed
