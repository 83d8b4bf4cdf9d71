#pragma once
// Child processes of the imanav tool (`imanav launch`, `imanav run --jobs`):
// this executable's path and a wait status in words.
#include <string>

namespace imanav::cli {

// The running imanav executable (/proc/self/exe); throws when unreadable.
std::string selfExe();
// "exit 2", "killed by signal 9", ... for a waitpid status.
std::string describeStatus(int status);

}  // namespace imanav::cli
