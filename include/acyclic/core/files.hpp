#pragma once
/// @file
/// File helpers: path resolution relative to the file that names a path, reading whole
/// files, and atomic writes (temporary file + rename, so an interrupted run never leaves a
/// truncated output and never destroys the previous one).
#include <cstddef>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"

namespace acyclic {

/// Reads a whole regular file of at most `maxBytes` (checked with fstat() before reading;
/// default limits::kMaxInputFileBytes of acyclic/core/limits.hpp). A FIFO, a device or a
/// socket is refused without blocking ("not a regular file").
/// @throws InputError naming the file if it is missing, not a regular file, too large or
/// unreadable.
std::string readFile(const std::string& path);
std::string readFile(const std::string& path, std::size_t maxBytes);

/// Why `path` cannot be read as an input file: "" when it is a regular file, else a short
/// reason ("not found", "is a directory, expected a file", "is not a regular file ...").
std::string whyNotReadable(const std::string& path);

/// @throws InputError naming the file when it is a regular file larger than `maxBytes`.
void checkFileSize(const std::string& path, std::size_t maxBytes);

/// Writes `contents` to `path` through `path.tmp.<pid>` and rename(2); the data goes first to
/// an unnamed O_TMPFILE file (named only once complete) where the file system allows, so a
/// run killed mid-write leaves neither a truncated output nor a truncated temporary file.
/// @throws Error naming the file on any failure (the previous file is left untouched).
void writeFileAtomic(const std::string& path, const std::string& contents);

/// Checks, before any work, that writeFileAtomic(path, ...) can succeed: `path` is not a
/// folder or a special file, and a file can be created in its folder (created and removed).
/// @throws InputError naming the file and `field` (such as "-o") otherwise.
void checkWritable(const std::string& path, const std::string& field);

/// `relative` resolved against the folder of `referencingFile` (absolute paths unchanged).
std::string resolveRelativeTo(const std::string& referencingFile, const std::string& relative);

bool fileExists(const std::string& path);

/// True for `package://NAME/path` URIs.
bool isPackageUri(const std::string& uri);

/// Resolves `package://NAME/rest` to a regular file: in each of `packageDirs` (a folder named
/// NAME, or a folder holding NAME/), then each ROS_PACKAGE_PATH entry, then `share/` under each
/// AMENT_PREFIX_PATH and CMAKE_PREFIX_PATH entry (the package search path of
/// docs/robot-description.md). @return the path, or "" when not found; `searched` (optional)
/// receives the folders searched, comma separated. @throws InputError("", "", ...) for a
/// malformed URI.
std::string findPackageFile(const std::string& uri, const std::vector<std::string>& packageDirs,
                            std::string* searched = nullptr);

}  // namespace acyclic
