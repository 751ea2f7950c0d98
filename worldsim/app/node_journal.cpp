#include "worldsim/app/node_journal.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/core/hash.h"
#include "common/journal/journal.h"

namespace legged::worldsim {

namespace {

// FNV-1a over the bytes of the files the WorldDef is built from.
uint64_t config_hash(const std::vector<std::string>& paths) {
  Fnv1a64 h;
  for (const std::string& p : paths) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    h.add(bytes.str());
  }
  return h.value();
}

// True when `path` exists but holds no whole record, not even the header.
bool unborn(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return false;
  if (size < 8) return true;
  auto contents = journal::read(path);
  return contents.ok() && contents->records.empty();
}

}  // namespace

MatchHeader match_header(const WorldNodeOptions& o) {
  MatchHeader header;
  header.seed = o.seed;
  header.camera_mode = o.camera_mode;
  header.legs = o.legs;
  header.robots = o.robots;
  header.image_camera = o.image_camera;
  header.config_hash = config_hash({o.config_dir + "/field.yaml", o.config_dir + "/robot.yaml"});
  return header;
}

Expected<OpenedJournal> open_node_journal(const std::string& path, bool resume, const MatchHeader& header,
                                          World* world,
                                          const std::function<void(const World&, const TickInputs&)>& before_tick) {
  OpenedJournal out;
  if (resume && unborn(path)) {
    std::fprintf(stderr, "worldsim: --resume: %s holds no record yet: starting afresh\n", path.c_str());
    resume = false;
  }
  if (!resume) {
    auto w = WorldJournalWriter::create(path, header);
    if (!w) return w.status();
    out.writer = std::move(*w);
    return out;
  }
  auto contents = journal::read(path);
  if (!contents) return contents.status();
  const auto begin = std::chrono::steady_clock::now();
  auto replayed = replay_journal(path, *contents, header, world, before_tick);
  if (!replayed) return replayed.status();
  out.replay_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  auto w = WorldJournalWriter::append_to(path, *contents, replayed->codec);
  if (!w) return w.status();
  out.writer = std::move(*w);
  out.replayed = std::move(*replayed);
  out.torn_tail = contents->torn_tail;
  return out;
}

}  // namespace legged::worldsim
