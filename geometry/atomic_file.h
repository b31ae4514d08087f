// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file atomic_file.h
/// Outputs are written to a temporary file beside the target and renamed into place, so that an
/// interrupted run never leaves a half-written file that looks valid.
#include <string>

namespace driftstrip {

/// Write bytes to path atomically (temporary "path.tmp-XXXX" in the same folder, then rename).
/// @param[in] path target file
/// @param[in] bytes content
/// @throws InputError naming the path when the folder is missing or not writable
void write_file_atomic(const std::string& path, const std::string& bytes);

/// Read a whole file. @throws InputError naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace driftstrip
