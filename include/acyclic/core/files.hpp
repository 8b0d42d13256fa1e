#pragma once
/// @file
/// File helpers: path resolution relative to the file that names a path, reading whole
/// files, and atomic writes (temporary file + rename, so an interrupted run never leaves a
/// truncated output and never destroys the previous one).
#include <string>
#include <vector>

namespace acyclic {

/// Reads a whole file. @throws InputError naming the file if it cannot be read.
std::string readFile(const std::string& path);

/// Writes `contents` to `path` through `path.tmp.<pid>` and rename(2); the data goes first to
/// an unnamed O_TMPFILE file (named only once complete) where the file system allows, so a
/// run killed mid-write leaves neither a truncated output nor a truncated temporary file.
/// @throws Error naming the file on any failure (the previous file is left untouched).
void writeFileAtomic(const std::string& path, const std::string& contents);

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
