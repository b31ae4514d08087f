// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file output_folder.h
/// A result folder written whole or not at all: everything goes to DIR.partial, renamed to DIR at the end;
/// an earlier result in DIR is replaced only then (docs/formats.md#solve-outputs).
#include <filesystem>
#include <string>

namespace driftstrip::app {

class OutputFolder {
 public:
  /// @param[in] requested the -o argument @throws InputError for "." or a folder holding the working folder,
  ///            or an existing folder that is not an earlier driftstrip result
  explicit OutputFolder(const std::string& requested);
  ~OutputFolder();  ///< removes DIR.partial unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  /// Where to write now (DIR.partial).
  const std::filesystem::path& staging() const { return tmp_; }
  /// Move the earlier result aside, the new one in, and remove the earlier one.
  void commit();

 private:
  std::filesystem::path out_, tmp_;
  bool committed_ = false;
};

}  // namespace driftstrip::app
