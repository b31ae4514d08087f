// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/output_folder.h"

#include "geometry/errors.h"

namespace driftstrip::app {

namespace fs = std::filesystem;

OutputFolder::OutputFolder(const std::string& requested) {
  // "res/" and "res" are the same; "." or a parent of the working folder would be deleted on replacement.
  out_ = fs::absolute(requested).lexically_normal();
  if (!out_.has_filename()) out_ = out_.parent_path();
  for (fs::path p = fs::current_path(); !p.empty(); p = p.parent_path()) {
    if (p == out_) throw InputError(requested + ": the output folder would contain the working folder: choose a new folder for -o");
    if (p == p.parent_path()) break;
  }
  if (fs::exists(out_) && !(fs::is_directory(out_) && (fs::exists(out_ / "summary.json") || fs::is_empty(out_))))
    throw InputError(requested + ": exists and is not a driftstrip output folder (no summary.json): choose another -o");
  tmp_ = out_.parent_path() / (out_.filename().string() + ".partial");
  fs::remove_all(tmp_);
  fs::create_directories(tmp_);
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(tmp_, ec);
}

void OutputFolder::commit() {
  const fs::path old_result = out_.parent_path() / (out_.filename().string() + ".old");
  fs::remove_all(old_result);
  if (fs::exists(out_)) fs::rename(out_, old_result);
  fs::rename(tmp_, out_);
  fs::remove_all(old_result);
  committed_ = true;
}

}  // namespace driftstrip::app
