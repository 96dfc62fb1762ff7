// libavcodec encoders and libavformat muxers: frames converted (swscale RGBA to YUV 4:2:0, or
// the clip's palette for GIF), encoded, and written with exact timestamps.
#include "libav_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libavutil/rational.h>
#include <libswscale/swscale.h>
}

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <future>
#include <string>
#include <vector>

#include "signwright/export_video/gif_palette.hpp"

namespace signwright::export_video {
namespace {

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct Dictionary {
  AVDictionary* entries = nullptr;
  ~Dictionary() { av_dict_free(&entries); }
  void set(const char* key, const std::string& value) {
    av_dict_set(&entries, key, value.c_str(), 0);
  }
};

// The frame rate as a rational: 25 is 25/1, 29.97002997 is 30000/1001.
AVRational frameRate(double fps) {
  return av_d2q(fps, 1000000);
}

// One stream of one file: the codec, the muxer, and the packets between them.
class Muxer {
 public:
  struct Setup {
    const char* formatName = nullptr;
    const char* encoderName = nullptr;
    AVPixelFormat pixelFormat = AV_PIX_FMT_YUV420P;
    int width = 0, height = 0;
    AVRational timeBase{1, 1};
    AVRational frameRate{1, 1};
    int keyframeInterval = 0;  // 0: the encoder's own
    int threads = 1;
    bool tagBt709 = false;
    std::string title;
  };

  ~Muxer() {
    if (format_ != nullptr) {
      if (format_->pb != nullptr) avio_closep(&format_->pb);
      avformat_free_context(format_);
    }
    avcodec_free_context(&codec_);
    av_frame_free(&frame_);
    av_packet_free(&packet_);
  }

  static Result<std::unique_ptr<Muxer>> open(const std::filesystem::path& path, const Setup& setup,
                                             Dictionary& codecOptions, Dictionary& muxOptions) {
    auto muxer = std::make_unique<Muxer>();
    const std::string where = path.string() + ": ";
    int code =
        avformat_alloc_output_context2(&muxer->format_, nullptr, setup.formatName, path.c_str());
    if (code < 0 || muxer->format_ == nullptr) {
      return Error{where + "no " + setup.formatName + " muxer (" + avError(code) + ")"};
    }
    const AVCodec* codec = avcodec_find_encoder_by_name(setup.encoderName);
    if (codec == nullptr) {
      return Error{std::string("the FFmpeg libraries have no ") + setup.encoderName + " encoder"};
    }
    muxer->stream_ = avformat_new_stream(muxer->format_, nullptr);
    muxer->codec_ = avcodec_alloc_context3(codec);
    muxer->frame_ = av_frame_alloc();
    muxer->packet_ = av_packet_alloc();
    if (muxer->stream_ == nullptr || muxer->codec_ == nullptr || muxer->frame_ == nullptr ||
        muxer->packet_ == nullptr) {
      return Error{where + "out of memory"};
    }
    AVCodecContext* c = muxer->codec_;
    c->width = setup.width;
    c->height = setup.height;
    c->pix_fmt = setup.pixelFormat;
    c->time_base = setup.timeBase;
    c->framerate = setup.frameRate;
    c->sample_aspect_ratio = AVRational{1, 1};
    c->thread_count = setup.threads;
    if (setup.keyframeInterval > 0) c->gop_size = setup.keyframeInterval;
    if (setup.tagBt709) {
      c->color_range = AVCOL_RANGE_MPEG;
      c->colorspace = AVCOL_SPC_BT709;
      c->color_primaries = AVCOL_PRI_BT709;
      c->color_trc = AVCOL_TRC_BT709;
    }
    if ((muxer->format_->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
      c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    code = avcodec_open2(c, codec, &codecOptions.entries);
    if (code < 0) {
      return Error{where + "the " + setup.encoderName + " encoder does not open at " +
                   std::to_string(setup.width) + "x" + std::to_string(setup.height) + " (" +
                   avError(code) + ")"};
    }
    code = avcodec_parameters_from_context(muxer->stream_->codecpar, c);
    if (code < 0) return Error{where + avError(code)};
    muxer->stream_->time_base = setup.timeBase;
    muxer->stream_->avg_frame_rate = setup.frameRate;
    muxer->stream_->r_frame_rate = setup.frameRate;
    if (!setup.title.empty())
      av_dict_set(&muxer->format_->metadata, "title", setup.title.c_str(), 0);

    muxer->frame_->format = setup.pixelFormat;
    muxer->frame_->width = setup.width;
    muxer->frame_->height = setup.height;
    code = av_frame_get_buffer(muxer->frame_, 0);
    if (code < 0) return Error{where + "no frame buffer (" + avError(code) + ")"};

    code = avio_open(&muxer->format_->pb, path.c_str(), AVIO_FLAG_WRITE);
    if (code < 0) return Error{where + "cannot be created (" + avError(code) + ")"};
    code = avformat_write_header(muxer->format_, &muxOptions.entries);
    if (code < 0) return Error{where + "the header cannot be written (" + avError(code) + ")"};
    muxer->path_ = path.string();
    return muxer;
  }

  // The frame to fill next (its buffers not shared with the encoder any more).
  Result<AVFrame*> frame() {
    const int code = av_frame_make_writable(frame_);
    if (code < 0) return Error{path_ + ": " + avError(code)};
    return frame_;
  }
  AVCodecContext* codec() { return codec_; }
  AVFormatContext* format() { return format_; }

  // Encodes the frame filled last, at `pts` (the codec's time base) lasting `duration`.
  Status send(std::int64_t pts, std::int64_t duration) {
    frame_->pts = pts;
    durations_.push_back(duration);
    return sendFrame(frame_);
  }

  // Flushes the encoder, writes the trailer (for MP4 with +faststart: moves the index to the
  // front) and closes the file.
  Status finish() {
    if (Status flushed = sendFrame(nullptr); !flushed.ok()) return flushed;
    int code = av_write_trailer(format_);
    if (code < 0) return Error{path_ + ": the trailer cannot be written (" + avError(code) + ")"};
    code = avio_closep(&format_->pb);
    if (code < 0) return Error{path_ + ": cannot be closed (" + avError(code) + ")"};
    return {};
  }

 private:
  Status sendFrame(AVFrame* frame) {
    int code = avcodec_send_frame(codec_, frame);
    if (code < 0) return Error{path_ + ": the encoder refused a frame (" + avError(code) + ")"};
    for (;;) {
      code = avcodec_receive_packet(codec_, packet_);
      if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return {};
      if (code < 0) return Error{path_ + ": encoding failed (" + avError(code) + ")"};
      // Packets come in decoding order; each lasts as long as its frame.
      if (packet_->duration <= 0) {
        packet_->duration = packetIndex_ < durations_.size() ? durations_[packetIndex_] : 1;
      }
      ++packetIndex_;
      av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
      packet_->stream_index = stream_->index;
      code = av_interleaved_write_frame(format_, packet_);
      if (code < 0) return Error{path_ + ": cannot be written (" + avError(code) + ")"};
    }
  }

  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  std::string path_;
  std::vector<std::int64_t> durations_;
  std::size_t packetIndex_ = 0;
};

// H.264 and VP9: each frame converted to YUV 4:2:0 (BT.709, limited range) and encoded.
class YuvEncoder final : public FrameEncoder {
 public:
  YuvEncoder(std::unique_ptr<Muxer> muxer, int width, int height)
      : muxer_(std::move(muxer)), width_(width), height_(height) {}
  ~YuvEncoder() override { sws_freeContext(scaler_); }

  Status prepare() {
    const AVCodecContext* c = muxer_->codec();
    scaler_ = sws_getContext(c->width, c->height, AV_PIX_FMT_RGBA, c->width, c->height,
                             AV_PIX_FMT_YUV420P, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr,
                             nullptr);
    if (scaler_ == nullptr) return Error{"swscale cannot convert RGBA to YUV 4:2:0"};
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scaler_, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    return {};
  }

  Status encode(const plugin::Image& image) override {
    auto frame = muxer_->frame();
    if (!frame) return frame.error();
    const AVCodecContext* c = muxer_->codec();
    const std::uint8_t* source = image.rgba.data();
    int stride = width_ * 4;
    if (c->width != width_ || c->height != height_) {
      // Padded to the encoder's even size, the last column and row repeated.
      padded_.resize(static_cast<std::size_t>(c->width) * static_cast<std::size_t>(c->height) * 4);
      for (int y = 0; y < c->height; ++y) {
        const std::uint8_t* row = source + static_cast<std::size_t>(std::min(y, height_ - 1)) *
                                               static_cast<std::size_t>(stride);
        std::uint8_t* out =
            padded_.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(c->width) * 4;
        std::memcpy(out, row, static_cast<std::size_t>(stride));
        for (int x = width_; x < c->width; ++x) {
          std::memcpy(out + x * 4, row + (width_ - 1) * 4, 4);
        }
      }
      source = padded_.data();
      stride = c->width * 4;
    }
    const std::uint8_t* planes[1] = {source};
    const int strides[1] = {stride};
    sws_scale(scaler_, planes, strides, 0, c->height, (*frame)->data, (*frame)->linesize);
    return muxer_->send(next_++, 1);
  }

  Status finish() override { return muxer_->finish(); }

 private:
  std::unique_ptr<Muxer> muxer_;
  const int width_, height_;
  SwsContext* scaler_ = nullptr;
  std::vector<std::uint8_t> padded_;
  std::int64_t next_ = 0;
};

// GIF: one palette for the whole clip, so every frame is kept (compressed) until finish(), which
// builds the palette from all of them, then dithers (on two threads) and encodes each. Frame delays
// are in hundredths of a second: frame i starts at round(100 i / fps), and a frame that would last
// less than 2 hundredths (which players stretch to 10) is left out, the one before lasting longer.
class GifEncoder final : public FrameEncoder {
 public:
  GifEncoder(std::unique_ptr<Muxer> muxer, int width, int height, double fps)
      : muxer_(std::move(muxer)), width_(width), height_(height), fps_(fps) {}

  Status encode(const plugin::Image& image) override {
    const std::int64_t start = centiseconds(count_++);
    if (!frames_.empty() && start - frames_.back().start < kMinimumDelay) return {};
    const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    rgb_.resize(pixels * 3);
    for (std::size_t i = 0; i < pixels; ++i) {
      std::memcpy(rgb_.data() + i * 3, image.rgba.data() + i * 4, 3);
    }
    histogram_.add(rgb_);
    Stored stored;
    stored.start = start;
    uLongf size = compressBound(static_cast<uLong>(rgb_.size()));
    stored.bytes.resize(size);
    if (compress2(stored.bytes.data(), &size, rgb_.data(), static_cast<uLong>(rgb_.size()), 1) !=
        Z_OK) {
      return Error{"a GIF frame cannot be kept (zlib failed)"};
    }
    stored.bytes.resize(size);
    stored.bytes.shrink_to_fit();
    frames_.push_back(std::move(stored));
    return {};
  }

  Status finish() override {
    if (frames_.empty()) return Error{"no frames were added"};
    const std::vector<Rgb> colours = histogram_.medianCut(256);
    std::uint32_t palette[256] = {};
    for (std::size_t p = 0; p < colours.size(); ++p) {
      const Rgb& c = colours[p];
      palette[p] = 0xFF000000u | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
    }
    // Two frames at a time, the second dithered on a thread of its own with a mapper of its own
    // (the mappers cache what they look up); then both are encoded in order.
    const std::size_t pixels = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    struct Slot {
      PaletteMapper mapper;
      std::vector<std::uint8_t> rgb, indices;
    };
    std::array<Slot, 2> slots{Slot{PaletteMapper(colours), std::vector<std::uint8_t>(pixels * 3),
                                   std::vector<std::uint8_t>(pixels)},
                              Slot{PaletteMapper(colours), std::vector<std::uint8_t>(pixels * 3),
                                   std::vector<std::uint8_t>(pixels)}};
    const std::int64_t end = centiseconds(count_);
    for (std::size_t f = 0; f < frames_.size(); f += 2) {
      const bool pair = f + 1 < frames_.size();
      std::future<Status> second;
      if (pair) {
        second = std::async(std::launch::async, [this, &slots, f] { return map(slots[1], f + 1); });
      }
      const Status first = map(slots[0], f);
      const Status other = pair ? second.get() : Status{};
      if (!first.ok()) return first;
      if (!other.ok()) return other;
      for (std::size_t k = 0; k < (pair ? 2u : 1u); ++k) {
        if (Status sent = send(slots[k].indices, palette, f + k, end); !sent.ok()) return sent;
      }
    }
    return muxer_->finish();
  }

 private:
  static constexpr std::int64_t kMinimumDelay = 2;
  struct Stored {
    std::int64_t start = 0;           // hundredths of a second
    std::vector<std::uint8_t> bytes;  // RGB, deflated
  };
  // Kept frame `f` read back and dithered into the slot's indices.
  template <typename Slot>
  Status map(Slot& slot, std::size_t f) {
    uLongf size = static_cast<uLongf>(slot.rgb.size());
    if (uncompress(slot.rgb.data(), &size, frames_[f].bytes.data(),
                   static_cast<uLong>(frames_[f].bytes.size())) != Z_OK ||
        size != slot.rgb.size()) {
      return Error{"a kept GIF frame cannot be read back (zlib failed)"};
    }
    frames_[f].bytes = {};
    slot.mapper.dither(slot.rgb, width_, height_, slot.indices);
    return {};
  }

  // Frame `f`'s indices encoded, lasting until the next kept frame (or `end`).
  Status send(const std::vector<std::uint8_t>& indices, const std::uint32_t (&palette)[256],
              std::size_t f, std::int64_t end) {
    auto frame = muxer_->frame();
    if (!frame) return frame.error();
    for (int y = 0; y < height_; ++y) {
      std::memcpy((*frame)->data[0] + static_cast<std::ptrdiff_t>(y) * (*frame)->linesize[0],
                  indices.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width_),
                  static_cast<std::size_t>(width_));
    }
    std::memcpy((*frame)->data[1], palette, sizeof palette);
    const std::int64_t next = f + 1 < frames_.size() ? frames_[f + 1].start : end;
    if (f + 1 == frames_.size()) {
      // The muxer takes the last frame's delay from this option (otherwise it repeats the one
      // before).
      const std::int64_t last = std::max<std::int64_t>(next - frames_[f].start, kMinimumDelay);
      av_opt_set_int(muxer_->format()->priv_data, "final_delay", last, 0);
    }
    return muxer_->send(frames_[f].start, next - frames_[f].start);
  }

  std::int64_t centiseconds(std::int64_t frame) const {
    return static_cast<std::int64_t>(std::llround(static_cast<double>(frame) * 100.0 / fps_));
  }

  std::unique_ptr<Muxer> muxer_;
  const int width_, height_;
  const double fps_;
  std::int64_t count_ = 0;
  ColourHistogram histogram_;
  std::vector<Stored> frames_;
  std::vector<std::uint8_t> rgb_;
};

}  // namespace

Result<std::unique_ptr<FrameEncoder>> openVideoFile(const std::filesystem::path& path,
                                                    const VideoSettings& settings) {
  av_log_set_level(AV_LOG_ERROR);
  Muxer::Setup setup;
  setup.width = settings.width;
  setup.height = settings.height;
  setup.frameRate = frameRate(settings.fps);
  setup.timeBase = av_inv_q(setup.frameRate);
  setup.threads = settings.threads;
  setup.title = settings.title;
  setup.keyframeInterval = std::max(1, static_cast<int>(std::lround(2.0 * settings.fps)));
  Dictionary codecOptions, muxOptions;
  switch (settings.codec) {
    case VideoCodec::H264:
      setup.formatName = "mp4";
      setup.encoderName = "libx264";
      setup.tagBt709 = true;
      setup.width += setup.width % 2;
      setup.height += setup.height % 2;
      codecOptions.set("preset", settings.preset);
      codecOptions.set("crf", std::to_string(settings.quality));
      muxOptions.set("movflags", "+faststart");
      break;
    case VideoCodec::Vp9:
      setup.formatName = "webm";
      setup.encoderName = "libvpx-vp9";
      setup.tagBt709 = true;
      codecOptions.set("crf", std::to_string(settings.quality));
      codecOptions.set("b", "0");
      codecOptions.set("deadline", "good");
      codecOptions.set("cpu-used", std::to_string(settings.speed));
      codecOptions.set("row-mt", "1");
      break;
    case VideoCodec::Gif:
      setup.formatName = "gif";
      setup.encoderName = "gif";
      setup.pixelFormat = AV_PIX_FMT_PAL8;
      setup.timeBase = AVRational{1, 100};
      setup.keyframeInterval = 0;
      setup.threads = 1;
      muxOptions.set("loop", "0");
      break;
  }
  auto muxer = Muxer::open(path, setup, codecOptions, muxOptions);
  if (!muxer) return muxer.error();
  if (settings.codec == VideoCodec::Gif) {
    return std::unique_ptr<FrameEncoder>(std::make_unique<GifEncoder>(
        std::move(muxer).value(), settings.width, settings.height, settings.fps));
  }
  auto encoder =
      std::make_unique<YuvEncoder>(std::move(muxer).value(), settings.width, settings.height);
  if (Status prepared = encoder->prepare(); !prepared.ok()) return prepared.error();
  return std::unique_ptr<FrameEncoder>(std::move(encoder));
}

}  // namespace signwright::export_video
