#pragma once
/// Crash-safe file writing: temp file in the same folder, fsync, rename over the target, fsync
/// the folder. A reader sees either the old file or the new one, never a torn write.
#include <functional>
#include <ostream>
#include <string>

namespace gin::io {

/// Writes `content` to `path` atomically. Throws gin::Error naming the path (and errno's text,
/// e.g. "No space left on device") when it cannot; the old file is then untouched.
void write_file_atomic(const std::string& path, const std::string& content);

/// Same with a writer callback that streams into the temp file (for large or binary payloads).
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Reads a whole file; throws gin::Error naming the path when it cannot.
std::string read_file(const std::string& path);

/// fsyncs a regular file's data (throws gin::Error naming the path when fsync fails).
void sync_file(const std::string& path);

/// fsyncs a folder so that a rename inside it is durable.
void sync_directory(const std::string& dir);

}  // namespace gin::io
