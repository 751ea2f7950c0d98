// Clean shutdown on SIGINT/SIGTERM: the handlers only set a flag; every
// process loop polls shutdown_requested() between bounded waits and then
// tears its DDS entities down in order.
#pragma once

namespace legged::dds {

void install_shutdown_handlers();
bool shutdown_requested();
// For tests and for a process that decides to stop by itself.
void request_shutdown();

}  // namespace legged::dds
