// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file pdstrip_input.h
/// A complete pdstrip.inp for PDStrip (Soeding & Bertram, pdstrip.f90 of December 2014) beside a geometry
/// file written by offset_table_to_pdstrip, from a driftstrip case: the same ship, speeds and waves, so
/// that a user can run PDStrip on the same case (docs/formats.md#pdstrip).
#include <string>
#include <vector>

#include "apps/case_file.h"
#include "geometry/offset_table.h"
#include "solver/motions/motions.h"

namespace driftstrip::app {

/// The text of pdstrip.inp.
/// @param[in] c the case (speeds, wave lengths, density, gravity)
/// @param[in] t the offset table the geometry file was written from (drift angle, draft)
/// @param[in] mass_hull mass properties in hull axes about (0, 0, waterline) (case_mass_properties)
/// @param[in] geometry_file the geometry file's name as pdstrip.inp names it (PDStrip runs in its folder)
/// @param[in] sections sections in the geometry file (one flow-separation flag each)
/// @param[out] notes what the user should know when comparing (headings, roll damping)
/// @throws InputError when the case exceeds PDStrip's limits (200 wave lengths, 50 speeds)
std::string pdstrip_input(const SolveCase& c, const OffsetTable& t, const MassProperties& mass_hull, const std::string& geometry_file,
                          int sections, std::vector<std::string>* notes);

}  // namespace driftstrip::app
