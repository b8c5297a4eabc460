// conbe-bench-mcap: how fast conbe's MCAP writer takes the sim robot's heaviest load, two camera
// images (rgb8, 160x120 and 640x480 here by default) at 30 fps with the pipeline topics, through the
// recorder's queue and writer thread, and how fast the summary and a full scan read the file back.
//   conbe-bench-mcap [--seconds S] [--width W --height H] [--compression zstd|lz4|none] [-o FILE]
// Prints: messages, MB of messages, file MB, write MB/s (wall), CPU s, zstd ratio, info (summary) s,
// full scan s. The images are a rendered-like gradient with noise (a constant image would flatter zstd).
#include "conbe/mcap/reader.hpp"
#include "conbe/record/recording.hpp"
#include "conbe/runtime/command_line.hpp"

#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <thread>

namespace {
double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}
double since(std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); }
}  // namespace

int main(int argc, char** argv) {
  conbe::rt::CommandLine cli("conbe-bench-mcap", "MCAP write and read speed with two camera images at 30 fps");
  double seconds = 60;
  int width = 640, height = 480;
  std::string compression = "zstd", file = "/tmp/conbe_bench.mcap";
  cli.app().add_option("--seconds", seconds, "recorded time (frames = 30 x this)");
  cli.app().add_option("--width", width, "image width, px");
  cli.app().add_option("--height", height, "image height, px");
  cli.app().add_option("--compression", compression, "zstd | lz4 | none");
  cli.app().add_option("-o,--output", file, "the file written");
  if (const auto code = cli.parse(argc, argv)) return *code;

  std::mt19937 rng(1);
  std::vector<uint8_t> image(static_cast<size_t>(width) * height * 3 + 64);
  for (size_t i = 0; i < image.size(); ++i) image[i] = static_cast<uint8_t>((i / 3) % static_cast<size_t>(width) / 3 + rng() % 8);
  const std::vector<uint8_t> small(300, 7);

  conbe::record::RecordingOptions o;
  o.writer.compression = *conbe::mcap::parse_compression(compression);
  const double cpu0 = cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  uint64_t offered = 0, bytes = 0;
  {
    conbe::record::Recording r(file, o);
    const std::string img = "uint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n";
    const uint16_t head = r.add_channel("/conbe/eyes/image", "sensor_msgs/msg/Image", img, {});
    const uint16_t hand = r.add_channel("/conbe/camera/hand", "sensor_msgs/msg/Image", img, {});
    std::vector<uint16_t> pipeline;
    for (const char* t : {"/conbe/features/head", "/conbe/features/hand", "/conbe/dopamine", "/conbe/motivation", "/conbe/factors",
                          "/conbe/emotion", "/conbe/behavior", "/conbe/joint_targets/arm"})
      pipeline.push_back(r.add_channel(t, "std_msgs/msg/Empty", "", {}));
    const auto frames = static_cast<uint64_t>(seconds * 30);
    for (uint64_t f = 0; f < frames; ++f) {
      const uint64_t t_ns = f * 33'333'333;
      image[f % image.size()] ^= 1;  // every frame differs
      // As fast as the writer takes them: a full queue (counted as drops) is waited out.
      for (const uint16_t c : {head, hand})
        while (!r.offer(c, t_ns, t_ns, image)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      bytes += 2 * image.size();
      offered += 2;
      for (const uint16_t c : pipeline) {
        while (!r.offer(c, t_ns, t_ns, small)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        bytes += small.size();
        ++offered;
      }
    }
    r.finish();
    const auto p = r.progress();
    const double wall = since(t0), cpu = cpu_s() - cpu0;
    std::printf("written:   %llu messages, %.1f MB of messages, file %.1f MB (%s), %llu waits for a full queue\n",
                static_cast<unsigned long long>(p.messages), static_cast<double>(p.message_bytes) / 1e6,
                static_cast<double>(p.file_bytes) / 1e6, compression.c_str(), static_cast<unsigned long long>(p.dropped));
    std::printf("write:     %.2f s wall, %.2f s CPU: %.1f MB/s of messages; %.1f s of 30 fps recording per CPU s\n", wall, cpu,
                static_cast<double>(p.message_bytes) / 1e6 / wall, seconds / cpu);
    std::printf("ratio:     %.2f (messages / file)\n", static_cast<double>(p.message_bytes) / static_cast<double>(p.file_bytes));
  }
  auto t1 = std::chrono::steady_clock::now();
  const auto reader = conbe::mcap::Reader::open(file);
  const auto summary = reader.read_summary();
  std::printf("summary:   %.4f s (%zu chunk indexes, %llu messages)\n", since(t1), summary->chunk_indexes.size(),
              static_cast<unsigned long long>(summary->statistics->message_count));
  t1 = std::chrono::steady_clock::now();
  const auto scan = reader.scan(nullptr);
  const double scan_s = since(t1);
  std::printf("scan:      %.2f s, %.1f MB/s of file (every CRC)\n", scan_s,
              static_cast<double>(reader.size_bytes()) / 1e6 / scan_s);
  (void)offered;
  (void)bytes;
  return scan.complete ? 0 : 1;
}
