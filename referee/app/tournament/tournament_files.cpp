#include "referee/app/tournament/tournament_files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "referee/tournament/render.h"
#include "referee/tournament/tournament_json.h"

namespace legged::referee {

namespace tour = tournament;
using nlohmann::json;

std::string TournamentFiles::match_path(const std::string& id, const std::string& ext) const {
  return matches_dir() + "/" + id + ext;
}

std::string TournamentFiles::referee_result_path(const std::string& id) const {
  return match_path(id, ".logs") + "/referee-result.json";
}

Status lock_output(const TournamentFiles& files) {
  const std::string path = files.out + "/referee.lock";
  const int fd = open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (fd < 0) return Status::Error("--out: cannot open " + path);
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    return Status::Error("--out: " + files.out + " is in use by another tournament referee");
  }
  return Status::Ok();  // the descriptor stays open: the lock lasts as long as the process
}

Status write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream out(tmp);
    out << text;
    out.flush();
    if (!out) return Status::Error("--out: cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Status::Error("--out: cannot write " + path + ": " + ec.message());
  return Status::Ok();
}

Status save_tournament(const TournamentFiles& files, const tour::Tournament& t) {
  const std::pair<std::string, std::string> written[] = {
      {files.state_path(), tour::to_json(t).dump(2) + "\n"},
      {files.out + "/pools.md", tour::pool_tables_markdown(t)},
      {files.out + "/pools.json", tour::pool_tables_json(t).dump(2) + "\n"},
      {files.out + "/bracket.md", tour::bracket_markdown(t)},
      {files.out + "/bracket.json", tour::bracket_json(t).dump(2) + "\n"},
      {files.out + "/report.md", tour::report_markdown(t)},
  };
  for (const auto& [path, text] : written) {
    if (Status s = write_file_atomically(path, text); !s.ok()) return s;
  }
  return Status::Ok();
}

Expected<tour::Tournament> open_tournament(const TournamentFiles& files, const tour::TournamentDef& def,
                                           const std::string& def_path, bool resume, bool* resumed) {
  *resumed = false;
  const std::string state_path = files.state_path();
  if (resume && std::filesystem::exists(state_path)) {
    std::ifstream in(state_path);
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) return Status::Error("resume: " + state_path + ": not JSON");
    auto t = tour::tournament_from_json(j);
    if (!t) return Status::Error(state_path + ": " + t.status().message());
    const tour::TournamentDef& saved = t->def();
    if (saved.seed != def.seed) {
      return Status::Error("--seed: " + std::to_string(def.seed) + " differs from the resumed tournament's " +
                           std::to_string(saved.seed));
    }
    if (saved.half_s != def.half_s) {
      return Status::Error("--half: " + std::to_string(def.half_s) + " differs from the resumed tournament's " +
                           std::to_string(saved.half_s));
    }
    if (saved.teams != def.teams) {
      return Status::Error("resume: " + state_path + " is a tournament of other teams than " + def_path);
    }
    *resumed = true;
    return t;
  }
  return tour::Tournament::create(def);
}

Status write_forfeits(const TournamentFiles& files, const tour::Tournament& t) {
  for (const tour::Fixture& f : t.fixtures()) {
    const tour::MatchResult* r = t.result(f.id);
    if (!r || r->forfeit == tour::ForfeitBy::kNone) continue;
    const char* by = r->forfeit == tour::ForfeitBy::kHome   ? "home"
                     : r->forfeit == tour::ForfeitBy::kAway ? "away"
                                                            : "both";
    json j{{"match_id", f.id},
           {"stage", tour::stage_name(f.stage)},
           {"home", f.home},
           {"away", f.away},
           {"score", {r->home_goals, r->away_goals}},
           {"status", "forfeit"},
           {"forfeit_by", by},
           {"seed", f.match_seed}};
    if (Status s = write_file_atomically(files.match_path(f.id, ".json"), j.dump(2) + "\n"); !s.ok()) return s;
  }
  return Status::Ok();
}

void keep_failed_try(const TournamentFiles& files, const std::string& id, int k) {
  const std::string tag = ".try" + std::to_string(k);
  for (const char* ext : {".json", ".logs", ".jsonl", ".mcap"}) {
    const std::string from = files.match_path(id, ext);
    const std::string to = files.match_path(id, tag + ext);
    std::error_code ec;
    if (!std::filesystem::exists(from, ec)) continue;
    std::filesystem::remove_all(to, ec);
    std::filesystem::rename(from, to, ec);
  }
}

int played_count(const tour::Tournament& t) {
  int n = 0;
  for (const tour::Fixture& f : t.fixtures()) {
    const tour::MatchResult* r = t.result(f.id);
    if (r && r->forfeit == tour::ForfeitBy::kNone) ++n;
  }
  return n;
}

int playable_count(const tour::Tournament& t) {
  int forfeits = 0;
  for (const tour::Fixture& f : t.fixtures()) {
    const tour::MatchResult* r = t.result(f.id);
    if (r && r->forfeit != tour::ForfeitBy::kNone) ++forfeits;
  }
  return tour::kMatchCount - forfeits;
}

}  // namespace legged::referee
