// SIGINT/SIGTERM set a flag that long loops poll; they then checkpoint and exit with
// ExitCode::interrupted instead of dying mid-write.
#pragma once

namespace hydem {

void install_interrupt_handlers();
bool interrupt_requested();
void clear_interrupt();

}  // namespace hydem
