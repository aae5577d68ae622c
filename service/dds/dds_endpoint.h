#pragma once

#include <stdexcept>
#include <string>

#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "service/dds/dds_participant.h"

namespace gazed {

/// Creates `topic_name` with the type of PubSubType (a fastddsgen-generated
/// "...PubSubType") on `dds`, registering the type first. One endpoint per topic and
/// participant: a second one on the same topic fails.
template <typename PubSubType>
eprosima::fastdds::dds::Topic* CreateTopic(DdsParticipant& dds, const std::string& topic_name) {
  namespace fdds = eprosima::fastdds::dds;
  fdds::TypeSupport type(new PubSubType());
  type.register_type(dds.participant());
  auto* topic = dds.participant()->create_topic(topic_name, type.get_type_name(),
                                                fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + topic_name);
  return topic;
}

/// A DataWriter of one generated type on one topic. Thread-safe as Fast DDS writers are.
template <typename PubSubType>
class TypedWriter {
 public:
  using Message = typename PubSubType::type;

  /// @throws std::runtime_error if the topic or writer cannot be created.
  TypedWriter(DdsParticipant& dds, const std::string& topic_name,
              const eprosima::fastdds::dds::DataWriterQos& qos)
      : dds_(dds), topic_(CreateTopic<PubSubType>(dds, topic_name)) {
    writer_ = dds.publisher()->create_datawriter(topic_, qos);
    if (writer_ == nullptr) throw std::runtime_error("cannot create DDS writer on " + topic_name);
  }
  ~TypedWriter() {
    dds_.publisher()->delete_datawriter(writer_);
    dds_.participant()->delete_topic(topic_);
  }
  TypedWriter(const TypedWriter&) = delete;
  TypedWriter& operator=(const TypedWriter&) = delete;

  /// Returns false if Fast DDS refused the sample.
  bool Write(Message& message) { return writer_->write(&message); }

  /// Readers currently matched.
  int matched_readers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  DdsParticipant& dds_;
  eprosima::fastdds::dds::Topic* topic_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// A DataReader of one generated type on one topic, read by polling or waiting.
template <typename PubSubType>
class TypedReader {
 public:
  using Message = typename PubSubType::type;

  /// @throws std::runtime_error if the topic or reader cannot be created.
  TypedReader(DdsParticipant& dds, const std::string& topic_name,
              const eprosima::fastdds::dds::DataReaderQos& qos)
      : dds_(dds), topic_(CreateTopic<PubSubType>(dds, topic_name)) {
    reader_ = dds.subscriber()->create_datareader(topic_, qos);
    if (reader_ == nullptr) throw std::runtime_error("cannot create DDS reader on " + topic_name);
  }
  ~TypedReader() {
    dds_.subscriber()->delete_datareader(reader_);
    dds_.participant()->delete_topic(topic_);
  }
  TypedReader(const TypedReader&) = delete;
  TypedReader& operator=(const TypedReader&) = delete;

  /// Waits up to `timeout_s` for a sample and takes it. `sequence` gets the writer's
  /// sequence number (consecutive per writer: a gap is a lost sample). False on timeout.
  bool Take(double timeout_s, Message* message, int64_t* sequence = nullptr) {
    namespace fdds = eprosima::fastdds::dds;
    const auto deadline = eprosima::fastrtps::Duration_t(timeout_s);
    while (true) {
      fdds::SampleInfo info;
      if (reader_->take_next_sample(message, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        if (sequence != nullptr) *sequence = info.sample_identity.sequence_number().to64long();
        return true;
      }
      if (!reader_->wait_for_unread_message(deadline)) return false;
    }
  }

  /// Writers currently matched.
  int matched_writers() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 private:
  DdsParticipant& dds_;
  eprosima::fastdds::dds::Topic* topic_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace gazed
