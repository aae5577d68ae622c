#pragma once

#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

namespace gazed {

/// How a process joins the DDS domain. The defaults keep discovery and data on loopback.
struct DdsOptions {
  int domain = 0;                         ///< 0..232
  std::string interface = "127.0.0.1";    ///< IPv4 of the interface to use, or "any"
  std::vector<std::string> peers;         ///< other hosts, IPv4, found by unicast discovery
  bool shared_memory = true;              ///< SHM between local processes, if /dev/shm allows
  int shm_segment_mib = 8;                ///< SHM segment, MiB: holds whole frames
  std::string name = "gazed";             ///< participant name other tools show

  /// True if every field is in range; else false naming the offending key and value.
  bool IsValid(std::string* error) const;
};

/// One DomainParticipant with gazed's transport setup (UDPv4 with 4 MiB socket buffers on
/// the chosen interface, unicast peers, optional shared memory), plus one publisher and
/// one subscriber. Entities made from it must be deleted before it is destroyed.
class DdsParticipant {
 public:
  /// @throws ConfigError for options that are not valid, std::runtime_error if the
  /// participant cannot be created, saying why.
  explicit DdsParticipant(const DdsOptions& options);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

  /// Whether shared memory is in use (false if disabled or /dev/shm was too small).
  bool shared_memory() const { return shared_memory_; }
  /// Human-readable transport summary for logs and status.
  const std::string& transport_summary() const { return summary_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  bool shared_memory_ = false;
  std::string summary_;
};

}  // namespace gazed
