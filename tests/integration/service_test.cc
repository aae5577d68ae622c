// gazed as its users meet it: the real binary, its gRPC API and its DDS streams.
#include <signal.h>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/StatusPubSubTypes.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/version.h"
#include "service/base/wall_clock.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"
#include "tests/integration/socket_addresses.h"

namespace gazed::testing {
namespace {

using grpc::health::v1::HealthCheckResponse;

HealthCheckResponse::ServingStatus Health(GazedProcess& gazed, const std::string& service) {
  auto stub = grpc::health::v1::Health::NewStub(gazed.channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  HealthCheckResponse response;
  const grpc::Status status = stub->Check(&context, request, &response);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return response.status();
}

gaze::v1::Status GetStatus(GazedProcess& gazed) {
  auto stub = gaze::v1::Gaze::NewStub(gazed.channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  gaze::v1::Status status;
  const grpc::Status result = stub->GetStatus(&context, {}, &status);
  EXPECT_TRUE(result.ok()) << result.error_message();
  return status;
}

DdsParticipant Participant(int domain) {
  DdsOptions options;
  options.domain = domain;
  options.name = "service_test";
  return DdsParticipant(options);
}

void ExpectCleanExitOn(int signal_number, GazedProcess& gazed) {
  const auto start = std::chrono::steady_clock::now();
  gazed.process().Signal(signal_number);
  // A hang guard, not a speed assertion: the 2 s shutdown figure is measured separately.
  const auto code = gazed.process().Wait(std::chrono::seconds(20));
  ASSERT_TRUE(code.has_value()) << "gazed did not exit after signal " << signal_number;
  EXPECT_EQ(*code, 0) << gazed.process().Stderr();
  std::printf("gazed exited %.0f ms after signal %d\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count(),
              signal_number);
  EXPECT_NE(gazed.process().Stderr().find("INFO  gazed stopped"), std::string::npos);
}

TEST(ServiceTest, HealthStatusFramesHeartbeatAndCleanShutdown) {
  GazedProcess gazed;
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  EXPECT_EQ(Health(gazed, ""), HealthCheckResponse::SERVING);
  EXPECT_EQ(Health(gazed, "gaze.v1.Gaze"), HealthCheckResponse::SERVING);

  DdsParticipant dds = Participant(gazed.domain());
  TypedReader<sensor_msgs::msg::ImagePubSubType> frames(dds, ImageTopic("camera"),
                                                        FrameReaderQos());
  TypedReader<gaze_msgs::msg::StatusPubSubType> heartbeat(dds, kStatusTopic, StatusReaderQos());

  sensor_msgs::msg::Image image;
  int64_t previous = -1;
  for (int i = 0; i < 10; ++i) {
    int64_t sequence = 0;
    ASSERT_TRUE(frames.Take(10.0, &image, &sequence)) << "no frame " << i << " over DDS";
    if (previous >= 0) {
      EXPECT_EQ(sequence, previous + 1) << "frame dropped";
    }
    previous = sequence;
  }
  EXPECT_EQ(image.width(), 320u);
  EXPECT_EQ(image.height(), 240u);
  EXPECT_EQ(image.encoding(), "rgb8");
  EXPECT_EQ(image.step(), 960u);
  EXPECT_EQ(image.data().size(), 320u * 240u * 3u);
  EXPECT_EQ(image.header().frame_id(), "camera_optical_frame");
  EXPECT_NEAR(static_cast<double>(FromStamp(image.header().stamp())),
              static_cast<double>(WallClockNs()), 60e9)
      << "live frames are stamped with the wall clock";

  gaze_msgs::msg::Status beat;
  ASSERT_TRUE(heartbeat.Take(10.0, &beat)) << "no heartbeat on " << kStatusTopic;
  EXPECT_EQ(beat.version(), kVersion);
  EXPECT_EQ(beat.camera_source(), "test_scene");

  const gaze::v1::Status status = GetStatus(gazed);
  EXPECT_EQ(status.version(), kVersion);
  EXPECT_GE(status.frames_processed(), 10u);
  EXPECT_GT(status.frame_rate_hz(), 0);
  EXPECT_GT(status.uptime().seconds() * 1'000'000'000 + status.uptime().nanos(), 0);
  EXPECT_EQ(status.robot_source(), "none");
  EXPECT_EQ(status.dds_domain(), static_cast<uint32_t>(gazed.domain()));
  ASSERT_EQ(status.cameras_size(), 1);
  EXPECT_EQ(status.cameras(0).source(), "test_scene");
  EXPECT_EQ(status.cameras(0).topic(), "rt/gazed/camera/image_raw");
  EXPECT_DOUBLE_EQ(status.cameras(0).target_rate_hz(), 30);
  EXPECT_GE(status.cameras(0).frames(), 10u);
  std::map<std::string, gaze::v1::ModuleStatus::State> modules;
  for (const auto& module : status.modules()) modules[module.name()] = module.state();
  EXPECT_EQ(modules["camera"], gaze::v1::ModuleStatus::RUNNING);
  EXPECT_EQ(modules["dds"], gaze::v1::ModuleStatus::RUNNING);
  EXPECT_EQ(modules["grpc"], gaze::v1::ModuleStatus::RUNNING);

  ExpectCleanExitOn(SIGTERM, gazed);
}

TEST(ServiceTest, EverySocketStaysOnLoopbackByDefault) {
  GazedProcess gazed;
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  const std::vector<SocketAddress> sockets = SocketsOf(gazed.process().pid());
  int udp = 0, listeners = 0;
  for (const auto& socket : sockets) {
    udp += socket.protocol == "udp";
    listeners += socket.listening;
    // 239.255.0.1 is DDS's discovery multicast group, joined on loopback only.
    EXPECT_TRUE(socket.address == "127.0.0.1" || socket.address == "239.255.0.1")
        << socket.protocol << " socket on " << socket.address << ":" << socket.port;
  }
  EXPECT_GE(udp, 2) << "DDS discovery and data sockets";
  EXPECT_EQ(listeners, 1) << "the gRPC listener";
}

TEST(ServiceTest, VgaFramesArriveWithoutDrops) {
  GazedProcess gazed({"--set", "camera.width=640", "--set", "camera.height=480"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  DdsParticipant dds = Participant(gazed.domain());
  TypedReader<sensor_msgs::msg::ImagePubSubType> frames(dds, ImageTopic("camera"),
                                                        FrameReaderQos());
  sensor_msgs::msg::Image image;
  int64_t first = -1, last = -1;
  for (int i = 0; i < 60; ++i) {
    ASSERT_TRUE(frames.Take(10.0, &image, &last)) << "no frame " << i;
    if (first < 0) first = last;
    ASSERT_EQ(image.data().size(), 640u * 480u * 3u);
  }
  EXPECT_EQ(last - first, 59) << "frames were dropped between sequence " << first << " and " << last;
  ExpectCleanExitOn(SIGINT, gazed);
}

TEST(ServiceTest, VideoFileSourceStreamsItsFrames) {
  const std::string video = ::testing::TempDir() + "/gazed-service-test.avi";
  {
    cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {64, 48});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 5; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(40 * i, 0, 0)));
  }
  GazedProcess gazed({"--set", "camera.source=video", "--set", "camera.video_path=" + video});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  DdsParticipant dds = Participant(gazed.domain());
  TypedReader<sensor_msgs::msg::ImagePubSubType> frames(dds, ImageTopic("camera"),
                                                        FrameReaderQos());
  sensor_msgs::msg::Image image;
  ASSERT_TRUE(frames.Take(10.0, &image));
  EXPECT_EQ(image.width(), 64u);
  EXPECT_EQ(image.height(), 48u);
  EXPECT_EQ(GetStatus(gazed).cameras(0).source(), "video:" + video);
  ExpectCleanExitOn(SIGTERM, gazed);
}

}  // namespace
}  // namespace gazed::testing
