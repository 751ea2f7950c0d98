#include "referee/tournament/draw.h"

#include <algorithm>
#include <set>

#include "common/core/rng.h"

namespace legged::referee::tournament {

namespace {

// Stream offsets within RngEntity::kTournament.
constexpr uint64_t kDrawStream = 0;
constexpr uint64_t kLotsStream = 1;  // + pool index

template <typename T>
void shuffle(std::vector<T>* v, RngStream* rng) {
  for (size_t i = v->size(); i > 1; --i) std::swap((*v)[i - 1], (*v)[rng->below(i)]);
}

struct Search {
  const std::vector<std::string>& order;              // placement order
  const std::vector<std::vector<int>>& pool_order;    // per team, pools to try
  const std::vector<std::vector<size_t>>& groups_of;  // per team, its groups
  std::vector<std::vector<int>> pools;                // team indices into `order`
  std::vector<std::set<size_t>> pool_groups;          // groups present in each pool

  bool fits(size_t t, int p) const {
    if (static_cast<int>(pools[p].size()) >= kPoolSize) return false;
    for (size_t g : groups_of[t]) {
      if (pool_groups[p].count(g)) return false;
    }
    return true;
  }
  // Depth-first placement with backtracking; 12 teams make this instant.
  bool place(size_t t) {
    if (t == order.size()) return true;
    for (int p : pool_order[t]) {
      if (!fits(t, p)) continue;
      pools[p].push_back(static_cast<int>(t));
      for (size_t g : groups_of[t]) pool_groups[p].insert(g);
      if (place(t + 1)) return true;
      pools[p].pop_back();
      for (size_t g : groups_of[t]) pool_groups[p].erase(g);
    }
    return false;
  }
};

}  // namespace

Expected<std::vector<Pool>> draw_pools(const std::vector<std::string>& teams,
                                       const std::vector<std::vector<std::string>>& separate, uint64_t seed) {
  if (static_cast<int>(teams.size()) != kTeamCount) {
    return Status::Error("draw: need " + std::to_string(kTeamCount) + " teams, got " + std::to_string(teams.size()));
  }
  for (const auto& group : separate) {
    for (const auto& t : group) {
      if (std::find(teams.begin(), teams.end(), t) == teams.end()) {
        return Status::Error("draw: '" + t + "' is in a separate group but not in the tournament");
      }
    }
  }
  RngStream rng(seed, RngEntity::kTournament, kDrawStream);
  // Pots: a random order, then the teams in more groups first (stable), so
  // the top seeds are placed first and head their pools.
  std::vector<std::string> order = teams;
  std::sort(order.begin(), order.end());  // the config's order must not matter
  shuffle(&order, &rng);
  auto pot_key = [&](const std::string& t) {
    long count = 0;
    size_t first = separate.size();
    for (size_t g = 0; g < separate.size(); ++g) {
      if (std::find(separate[g].begin(), separate[g].end(), t) == separate[g].end()) continue;
      ++count;
      first = std::min(first, g);
    }
    return std::make_pair(-count, first);  // more groups first, then by first group
  };
  std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) { return pot_key(a) < pot_key(b); });

  std::vector<std::vector<size_t>> groups_of(order.size());
  std::vector<std::vector<int>> pool_order(order.size());
  for (size_t t = 0; t < order.size(); ++t) {
    for (size_t g = 0; g < separate.size(); ++g) {
      if (std::find(separate[g].begin(), separate[g].end(), order[t]) != separate[g].end()) {
        groups_of[t].push_back(g);
      }
    }
    pool_order[t] = {0, 1, 2, 3};
    shuffle(&pool_order[t], &rng);  // drawn up front: backtracking draws nothing
  }
  Search search{order, pool_order, groups_of, std::vector<std::vector<int>>(kPoolCount),
                std::vector<std::set<size_t>>(kPoolCount)};
  if (!search.place(0)) {
    return Status::Error("draw: the separate groups cannot all be kept in different pools (" +
                         std::to_string(kPoolCount) + " pools of " + std::to_string(kPoolSize) + ")");
  }
  std::vector<Pool> pools(kPoolCount);
  for (int p = 0; p < kPoolCount; ++p) {
    pools[p].letter = static_cast<char>('A' + p);
    for (int t : search.pools[p]) pools[p].teams.push_back(order[t]);
    pools[p].lots = pools[p].teams;
    std::sort(pools[p].lots.begin(), pools[p].lots.end());
    RngStream lots(seed, RngEntity::kTournament, kLotsStream + p);
    shuffle(&pools[p].lots, &lots);
  }
  return pools;
}

}  // namespace legged::referee::tournament
