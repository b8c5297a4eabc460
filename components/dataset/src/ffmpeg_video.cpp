#include "conbe/dataset/ffmpeg_video.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libavutil/frame.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstdint>
#include <mutex>
#include <stdexcept>

namespace conbe::dataset {
namespace {

/// The row alignment of OpenCV's converted frames (av_frame_get_buffer's `align`).
constexpr int kRowAlignment_bytes = 32;

std::string ffmpeg_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

/// The clockwise turn of the file's display matrix, in degrees (0, 90, 180 or 270), as OpenCV
/// reads it (CAP_PROP_ORIENTATION_META).
int rotation_of(const AVStream& stream) {
  const uint8_t* matrix = av_stream_get_side_data(&stream, AV_PKT_DATA_DISPLAYMATRIX, nullptr);
  if (matrix == nullptr) return 0;
  int degrees = -static_cast<int>(std::lround(av_display_rotation_get(reinterpret_cast<const int32_t*>(matrix))));
  if (degrees < 0) degrees += 360;
  return degrees;
}

}  // namespace

struct FfmpegVideo::State {
  std::string path;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* picture = nullptr;
  AVFrame* converted = nullptr;  // BGR24 at the coded size, 32-byte aligned rows (as OpenCV's)
  SwsContext* convert = nullptr;
  int stream = -1;
  int width_px = 0;  // the stream's frame size, before the turn
  int height_px = 0;
  int rotation_deg = 0;
  bool draining = false;  // the end of the file was sent to the decoder

  ~State() {
    sws_freeContext(convert);
    av_frame_free(&converted);
    av_frame_free(&picture);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error("video '" + path + "': " + what); }

  void convert_picture(cv::Mat& bgr) {
    const int coded_w = codec->coded_width, coded_h = codec->coded_height;
    convert = sws_getCachedContext(convert, coded_w, coded_h, static_cast<AVPixelFormat>(picture->format), coded_w, coded_h,
                                   AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr, nullptr);
    if (convert == nullptr) fail("no conversion from its pixel format to BGR");
    // The usual case (an MJPEG camera's): the coded size is the frame's and nothing turns, so the
    // conversion writes into `bgr` itself (one 640x480 copy and buffer less per frame), when its
    // rows are aligned as OpenCV's buffer's are (swscale's vector code may take another path otherwise).
    if (coded_w == width_px && coded_h == height_px && rotation_deg == 0) {
      bgr.create(height_px, width_px, CV_8UC3);
      if (reinterpret_cast<uintptr_t>(bgr.data) % kRowAlignment_bytes == 0 && bgr.step[0] % kRowAlignment_bytes == 0) {
        uint8_t* rows[4] = {bgr.data, nullptr, nullptr, nullptr};
        const int steps[4] = {static_cast<int>(bgr.step[0]), 0, 0, 0};
        sws_scale(convert, picture->data, picture->linesize, 0, picture->height, rows, steps);
        return;
      }
    }
    if (converted == nullptr || converted->width != coded_w || converted->height != coded_h) {
      av_frame_free(&converted);
      converted = av_frame_alloc();
      if (converted == nullptr) fail("out of memory");
      converted->format = AV_PIX_FMT_BGR24;
      converted->width = coded_w;
      converted->height = coded_h;
      if (av_frame_get_buffer(converted, kRowAlignment_bytes) != 0) fail("out of memory");
    }
    sws_scale(convert, picture->data, picture->linesize, 0, picture->height, converted->data, converted->linesize);
    const cv::Mat view(height_px, width_px, CV_8UC3, converted->data[0], static_cast<size_t>(converted->linesize[0]));
    switch (rotation_deg) {
      case 90: cv::rotate(view, bgr, cv::ROTATE_90_CLOCKWISE); break;
      case 180: cv::rotate(view, bgr, cv::ROTATE_180); break;
      case 270: cv::rotate(view, bgr, cv::ROTATE_90_COUNTERCLOCKWISE); break;
      default: view.copyTo(bgr); break;
    }
  }

  /// The next packet of the video stream into `packet`; false at the end of the file (or a read
  /// error, which ends it as it did for OpenCV).
  bool read_packet() {
    for (;;) {
      const int r = av_read_frame(format, packet);
      if (r == AVERROR(EAGAIN)) continue;
      if (r < 0) return false;
      if (packet->stream_index == stream) return true;
      av_packet_unref(packet);
    }
  }
};

FfmpegVideo::FfmpegVideo(const std::string& path) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.path = path;
  // Our own reports name a frame that does not decode; FFmpeg's lines would repeat them per frame.
  // Once per process: FFmpeg's level is one, and each camera opens its video on its own thread.
  static std::once_flag quiet;
  std::call_once(quiet, [] { av_log_set_level(AV_LOG_FATAL); });
  if (const int r = avformat_open_input(&s.format, path.c_str(), nullptr, nullptr); r < 0) s.fail(ffmpeg_error(r));
  if (const int r = avformat_find_stream_info(s.format, nullptr); r < 0) s.fail(ffmpeg_error(r));
  for (unsigned i = 0; i < s.format->nb_streams && s.stream < 0; ++i)
    if (s.format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) s.stream = static_cast<int>(i);
  if (s.stream < 0) s.fail("no video stream");
  const AVStream& stream = *s.format->streams[s.stream];
  const AVCodec* decoder = avcodec_find_decoder(stream.codecpar->codec_id);
  if (decoder == nullptr) s.fail("no decoder for its codec " + std::string(avcodec_get_name(stream.codecpar->codec_id)));
  s.codec = avcodec_alloc_context3(decoder);
  s.packet = av_packet_alloc();
  s.picture = av_frame_alloc();
  if (s.codec == nullptr || s.packet == nullptr || s.picture == nullptr) s.fail("out of memory");
  if (const int r = avcodec_parameters_to_context(s.codec, stream.codecpar); r < 0) s.fail(ffmpeg_error(r));
  // One decoding thread: replay decodes each camera on a thread of its own already (DecodeAhead);
  // the pixels do not depend on it.
  s.codec->thread_count = 1;
  if (const int r = avcodec_open2(s.codec, decoder, nullptr); r < 0) s.fail("cannot open its decoder: " + ffmpeg_error(r));
  s.width_px = stream.codecpar->width;
  s.height_px = stream.codecpar->height;
  s.rotation_deg = rotation_of(stream);
}

FfmpegVideo::~FfmpegVideo() = default;

int FfmpegVideo::width_px() const { return state_->rotation_deg % 180 != 0 ? state_->height_px : state_->width_px; }
int FfmpegVideo::height_px() const { return state_->rotation_deg % 180 != 0 ? state_->width_px : state_->height_px; }

std::string FfmpegVideo::codec_name() const { return avcodec_get_name(state_->codec->codec_id); }

VideoRead FfmpegVideo::next_frame(cv::Mat& bgr) {
  State& s = *state_;
  for (;;) {
    const int received = avcodec_receive_frame(s.codec, s.picture);
    if (received == 0) {
      s.convert_picture(bgr);
      return VideoRead::Frame;
    }
    if (received == AVERROR_EOF) return VideoRead::End;
    if (received != AVERROR(EAGAIN)) return VideoRead::Undecodable;
    if (s.draining) return VideoRead::End;
    if (!s.read_packet()) {
      s.draining = true;
      avcodec_send_packet(s.codec, nullptr);  // the frames the decoder still holds come out
      continue;
    }
    const int sent = avcodec_send_packet(s.codec, s.packet);
    av_packet_unref(s.packet);
    if (sent < 0 && sent != AVERROR(EAGAIN)) return VideoRead::Undecodable;
  }
}

VideoRead FfmpegVideo::next_packet(std::vector<uint8_t>& bytes) {
  State& s = *state_;
  if (!s.read_packet()) return VideoRead::End;
  bytes.assign(s.packet->data, s.packet->data + s.packet->size);
  av_packet_unref(s.packet);
  return VideoRead::Frame;
}

}  // namespace conbe::dataset
