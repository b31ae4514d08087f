// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file netcdf_output.h
/// `solve --netcdf FILE`: the results as the Dataset of driftstrip.to_xarray (docs/python.md), written in the
/// NetCDF classic format with 64-bit offsets (CDF-2; Unidata, "The NetCDF Classic Format Specification") by a
/// small writer of its own, so that xarray.open_dataset and Capytaine's readers open it without a NetCDF library
/// in the build. Complex values carry a last dimension `complex` = re, im (as Capytaine's separate_complex_values).
#include <string>

#include "solver/pipeline/results.h"
#include "solver/waves/waves.h"

namespace driftstrip::app {

/// The bytes of the NetCDF file of a solve. @param[in] r results @param[in] fluid density and gravity (attributes)
/// @param[in] lpp_m Lpp (attribute)
std::string results_netcdf(const SeakeepingResults& r, const Fluid& fluid, double lpp_m);

}  // namespace driftstrip::app
