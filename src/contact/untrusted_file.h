// Reading a file that a job names (an STL mesh, a CSV of waypoints): the job may come from
// someone else, so the file may be a FIFO that never ends, a device that never stops, or far too
// large. Only regular files are read, never more than a stated size.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace wiresim {

// Opens path read-only (non-blocking, close-on-exec, so a FIFO or a device cannot block the open),
// checks with fstat that it is a regular file and reads all of it. Throws std::runtime_error with a
// readable reason about "it" (no path in it; callers name the file first): the file cannot be
// opened, is a directory, FIFO, socket or device, is larger than max_bytes (checked before
// reading, and again while reading in case it grows), or a read fails.
[[nodiscard]] std::string read_regular_file(const std::filesystem::path& path,
                                            std::size_t max_bytes);

// At most max_chars characters of text for a message, with non-printable bytes (control
// characters, bytes that are not valid UTF-8) written as \xNN, \n, \t, \0 and "..." where it was
// cut: what a message may quote of something a user or a file wrote.
[[nodiscard]] std::string excerpt(std::string_view text, std::size_t max_chars = 40);

// Whether text is valid UTF-8 without control characters (C0, DEL, C1): what a name may be.
[[nodiscard]] bool is_printable_text(std::string_view text);

// "12.5 MiB", "512 bytes": a byte count for messages.
[[nodiscard]] std::string format_bytes(std::size_t bytes);

}  // namespace wiresim
