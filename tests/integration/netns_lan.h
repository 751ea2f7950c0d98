// A simulated LAN of network namespaces for the multi-host tests: a switch
// namespace with a bridge (multicast snooping off, so DDS discovery's
// multicast floods like a hub) and one namespace per host, each joined to
// the bridge by a veth pair, with an address of the benchmarking range
// 198.18.0.0/24 and a multicast route on its own veth only. Nothing is
// created in, or routed to, the machine's own namespace: traffic stays
// inside these namespaces.
//
// The constructor creates them (removing leftovers of an earlier run with
// the same prefix first); the destructor kills every process left in them
// and deletes them, so a failing test removes them too. Needs root
// (`ip netns`): available() says whether this process can.
#pragma once

#include <string>
#include <vector>

namespace legged::itest {

class NetnsLan {
 public:
  // Hosts are named by single words ("world", "red", ...); the namespace
  // of host H is <prefix>-H.
  NetnsLan(const std::string& prefix, const std::vector<std::string>& hosts);
  ~NetnsLan();
  NetnsLan(const NetnsLan&) = delete;
  NetnsLan& operator=(const NetnsLan&) = delete;

  // Root, and the `ip` tool is there.
  static bool available(std::string* why);
  // True when every namespace and link was created.
  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }

  std::string ns(const std::string& host) const { return prefix_ + "-" + host; }
  std::string address(const std::string& host) const;
  // Packets the host's veth has sent so far.
  long long tx_packets(const std::string& host) const;
  // Namespaces of this prefix that exist now.
  std::vector<std::string> existing() const;

  // Packets sent so far by the machine's own interfaces other than loopback
  // (what check-loopback-only counts).
  static long long host_tx_packets();

 private:
  bool run(const std::string& command);
  void remove_all();

  std::string prefix_;
  std::vector<std::string> hosts_;
  bool ok_ = false;
  std::string error_;
};

}  // namespace legged::itest
