// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file errors.h
/// The error family of the library. Every message names the file, the line or element, and what was
/// expected; the command line prints it and exits with the status of the family member
/// (docs/robustness.md): 2 for InputError, 1 for UnusableInputError.
#include <stdexcept>

namespace driftstrip {

/// Error in user input (file, option or value): it cannot be read or is out of range.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Input that is understood but unusable for the computation asked: a mesh with defects that change the
/// answer, a ship that is unstable at the given KG.
class UnusableInputError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace driftstrip
