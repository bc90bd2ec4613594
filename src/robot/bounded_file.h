// Reading a whole input file that a user names, safely: only regular files (a FIFO or a device
// would block or never end), and only up to a size limit.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace wiresim {

// Returns the contents of `path`. Throws std::runtime_error with a message that says why, not
// prefixed by the path (the caller adds its own context): the file does not exist or cannot be
// opened, is not a regular file (directory, FIFO, device, socket), is larger than max_bytes, or
// fails to read. The file is opened without blocking and checked on the open descriptor, so a
// FIFO swapped in after a check cannot hang the caller.
[[nodiscard]] std::string read_bounded_regular_file(const std::filesystem::path& path,
                                                    std::size_t max_bytes);

}  // namespace wiresim
