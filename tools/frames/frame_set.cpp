#include "tools/frames/frame_set.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace legged::tools {

namespace fs = std::filesystem;

namespace {

Status write_bytes(const fs::path& path, const void* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Status::Error(path.string() + ": cannot open for writing: " + std::strerror(errno));
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) return Status::Error(path.string() + ": write failed");
  return Status::Ok();
}

Expected<std::vector<uint8_t>> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path.string() + ": cannot open: " + std::strerror(errno));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Status::Error(path.string() + ": read failed");
  return bytes;
}

}  // namespace

Status write_frame_set(const std::string& dir, const FrameSet& set) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Status::Error(dir + ": cannot create directory: " + ec.message());
  const size_t pixels = static_cast<size_t>(set.width) * set.height;
  nlohmann::json index;
  index["format"] = kFrameSetFormat;
  index["version"] = kFrameSetVersion;
  index["width"] = set.width;
  index["height"] = set.height;
  index["pixel_format"] = "yuv-interleaved-u8";
  index["label_format"] = "colour-class-u8";
  nlohmann::json classes = nlohmann::json::array();
  for (int c = 0; c < kColourClassCount; ++c) classes.push_back(colour_class_name(static_cast<ColourClass>(c)));
  index["classes"] = classes;
  index["generator"] = set.generator;
  nlohmann::json frames = nlohmann::json::array();
  for (const LabelledFrame& f : set.frames) {
    if (f.yuv.size() != pixels * 3 || f.labels.size() != pixels) {
      return Status::Error(dir + ": frame " + f.name + " does not match the set's " + std::to_string(set.width) + "x" +
                           std::to_string(set.height));
    }
    const fs::path base = fs::path(dir) / f.name;
    if (Status s = write_bytes(base.string() + ".yuv", f.yuv.data(), f.yuv.size()); !s.ok()) return s;
    if (Status s = write_bytes(base.string() + ".labels", f.labels.data(), f.labels.size()); !s.ok()) return s;
    nlohmann::json j = f.meta;
    j["name"] = f.name;
    j["yuv"] = f.name + ".yuv";
    j["labels"] = f.name + ".labels";
    j["lighting"] = f.lighting;
    frames.push_back(std::move(j));
  }
  index["frames"] = std::move(frames);
  const std::string text = index.dump(1) + "\n";
  return write_bytes(fs::path(dir) / "index.json", text.data(), text.size());
}

Expected<FrameSet> read_frame_set(const std::string& dir) {
  const fs::path index_path = fs::path(dir) / "index.json";
  auto text = read_bytes(index_path);
  if (!text.ok()) return text.status();
  const std::string where = index_path.string();
  nlohmann::json index = nlohmann::json::parse(text.value().begin(), text.value().end(), nullptr, false);
  if (index.is_discarded() || !index.is_object()) return Status::Error(where + ": not valid JSON");
  if (index.value("format", "") != kFrameSetFormat) {
    return Status::Error(where + ": not a labelled frame set (format is not \"" + std::string(kFrameSetFormat) + "\")");
  }
  if (index.value("version", 0) != kFrameSetVersion) {
    return Status::Error(where + ": unsupported frame set version (this build reads version " +
                         std::to_string(kFrameSetVersion) + ")");
  }
  FrameSet set;
  set.width = index.value("width", 0);
  set.height = index.value("height", 0);
  if (set.width <= 0 || set.height <= 0 || set.width > 4096 || set.height > 4096) {
    return Status::Error(where + ": bad width/height");
  }
  if (index.contains("generator")) set.generator = index["generator"];
  if (!index.contains("frames") || !index["frames"].is_array()) return Status::Error(where + ": no \"frames\" array");
  const size_t pixels = static_cast<size_t>(set.width) * set.height;
  for (const nlohmann::json& j : index["frames"]) {
    if (!j.is_object() || !j.contains("yuv") || !j.contains("labels") || !j["yuv"].is_string() ||
        !j["labels"].is_string()) {
      return Status::Error(where + ": a frame entry lacks \"yuv\"/\"labels\" file names");
    }
    LabelledFrame f;
    f.name = j.value("name", j["yuv"].get<std::string>());
    f.lighting = j.value("lighting", 1.0);
    f.meta = j;
    const fs::path yuv_path = fs::path(dir) / j["yuv"].get<std::string>();
    const fs::path label_path = fs::path(dir) / j["labels"].get<std::string>();
    auto yuv = read_bytes(yuv_path);
    if (!yuv.ok()) return yuv.status();
    if (yuv.value().size() != pixels * 3) {
      return Status::Error(yuv_path.string() + ": " + std::to_string(yuv.value().size()) + " bytes, expected " +
                           std::to_string(pixels * 3));
    }
    auto labels = read_bytes(label_path);
    if (!labels.ok()) return labels.status();
    if (labels.value().size() != pixels) {
      return Status::Error(label_path.string() + ": " + std::to_string(labels.value().size()) + " bytes, expected " +
                           std::to_string(pixels));
    }
    f.yuv = std::move(yuv.value());
    f.labels.resize(pixels);
    for (size_t k = 0; k < pixels; ++k) {
      const auto c = colour_class_from_wire(labels.value()[k]);
      if (!c) {
        return Status::Error(label_path.string() + ": invalid colour class " + std::to_string(labels.value()[k]) +
                             " at pixel " + std::to_string(k));
      }
      f.labels[k] = *c;
    }
    set.frames.push_back(std::move(f));
  }
  return set;
}

}  // namespace legged::tools
