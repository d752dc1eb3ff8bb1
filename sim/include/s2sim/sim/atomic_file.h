#pragma once

#include <string>
#include <string_view>

namespace s2sim::sim {

// Writes `contents` to `path` so readers see either the old file or the complete new one, never
// a partial write: a temporary file beside the target, flushed to disk and renamed over it.
// What is not a regular file is written through instead, because replacing it would destroy it:
//  - a symbolic link: the file it points to (after all links) is replaced; the link stays;
//  - a character or block device, a FIFO (`/dev/null`, a pipe made with mkfifo): opened and
//    written; a Unix socket: connected to and written;
//  - `/dev/stdout`, `/dev/stderr`, `/dev/fd/N`, `/proc/self/fd/N`: written to descriptor N,
//    whatever it is (a pipe, a terminal, a file opened with `>>`).
// Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, std::string_view contents);

// Refuses an output path that is the same file as an input (also through links), which
// write_file_atomically would replace before anything read it again: throws s2sim::InputError
// "<output_option> <output>: is the same file as <input_option> <input>". Does nothing when
// either path is empty or does not exist, or when the output is not a regular file (a terminal
// can be both standard input and standard output).
void refuse_output_over_input(const std::string& output_option, const std::string& output,
                              const std::string& input_option, const std::string& input);

}  // namespace s2sim::sim
