#include "tests/integration/netns_lan.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace legged::itest {

namespace {

std::string capture(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}

}  // namespace

bool NetnsLan::available(std::string* why) {
  if (geteuid() != 0) {
    *why = "needs root to create network namespaces (ip netns); not root here";
    return false;
  }
  if (std::system("command -v ip >/dev/null 2>&1") != 0) {
    *why = "needs the ip tool (iproute2)";
    return false;
  }
  return true;
}

NetnsLan::NetnsLan(const std::string& prefix, const std::vector<std::string>& hosts)
    : prefix_(prefix), hosts_(hosts) {
  remove_all();
  const std::string sw = ns("switch");
  ok_ = run("ip netns add " + sw) && run("ip netns exec " + sw + " ip link set lo up") &&
        run("ip netns exec " + sw + " ip link add br0 type bridge mcast_snooping 0") &&
        run("ip netns exec " + sw + " ip link set br0 up");
  for (size_t i = 0; ok_ && i < hosts_.size(); ++i) {
    const std::string h = ns(hosts_[i]), port = "p" + std::to_string(i);
    ok_ = run("ip netns add " + h) && run("ip netns exec " + h + " ip link set lo up") &&
          run("ip netns exec " + sw + " ip link add " + port + " type veth peer name eth0 netns " + h) &&
          run("ip netns exec " + sw + " ip link set " + port + " master br0") &&
          run("ip netns exec " + sw + " ip link set " + port + " up") &&
          run("ip netns exec " + h + " ip addr add " + address(hosts_[i]) + "/24 dev eth0") &&
          run("ip netns exec " + h + " ip link set eth0 up") &&
          run("ip netns exec " + h + " ip route add 224.0.0.0/4 dev eth0");
  }
}

NetnsLan::~NetnsLan() { remove_all(); }

bool NetnsLan::run(const std::string& command) {
  const std::string out = capture(command + " 2>&1 && echo NETNS_OK");
  if (out.find("NETNS_OK") != std::string::npos) return true;
  error_ = command + ": " + out;
  return false;
}

void NetnsLan::remove_all() {
  std::vector<std::string> all = hosts_;
  all.push_back("switch");
  for (const auto& h : all) {
    const std::string name = ns(h);
    if (!std::filesystem::exists("/run/netns/" + name)) continue;
    std::system(("ip netns pids " + name + " 2>/dev/null | xargs -r kill -9 2>/dev/null").c_str());
    std::system(("ip netns del " + name + " 2>/dev/null").c_str());
  }
}

std::string NetnsLan::address(const std::string& host) const {
  for (size_t i = 0; i < hosts_.size(); ++i) {
    if (hosts_[i] == host) return "198.18.0." + std::to_string(i + 1);
  }
  return "";
}

long long NetnsLan::tx_packets(const std::string& host) const {
  return std::atoll(capture("ip netns exec " + ns(host) + " cat /sys/class/net/eth0/statistics/tx_packets").c_str());
}

std::vector<std::string> NetnsLan::existing() const {
  std::vector<std::string> out;
  const std::string list = capture("ip netns list");
  std::vector<std::string> all = hosts_;
  all.push_back("switch");
  for (const auto& h : all) {
    if (list.find(ns(h)) != std::string::npos) out.push_back(ns(h));
  }
  return out;
}

long long NetnsLan::host_tx_packets() {
  long long total = 0;
  for (const auto& e : std::filesystem::directory_iterator("/sys/class/net")) {
    if (e.path().filename() == "lo") continue;
    std::ifstream f(e.path() / "statistics" / "tx_packets");
    long long n = 0;
    if (f >> n) total += n;
  }
  return total;
}

}  // namespace legged::itest
