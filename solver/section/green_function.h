// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file green_function.h
/// The Green-function seam of the section solver (as Capytaine's abstract_green_function): the free-surface
/// Green function of the 2D section problem as the assembly uses it, the panel integrals of G and dG/dn_q
/// from blocks of field points, split into a frequency-independent stage (cached per section) and a
/// frequency-dependent one. The deep-water pulsating source is the first implementation; a finite-depth or
/// a current-aware kernel is a second class beside it, chosen by BemOptions::green_function, and the
/// assembly (SectionSolver) does not change.
#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "solver/section/kernel_isa.h"

namespace driftstrip {

namespace detail {
struct SplitRows;
}

/// The kernels a section can be solved with.
enum class GreenFunctionKind {
  DeepWater,  ///< the pulsating source in infinite depth (docs/theory.md section 2; Wehausen & Laitone 1960)
};

/// The pieces of a section as straight panels, as the Green function integrates over them.
struct PanelledPieces {
  std::vector<std::vector<Eigen::Vector2d>> nodes;    ///< per piece, #P + 1 nodes (z <= 0)
  std::vector<std::vector<Eigen::Vector2d>> normals;  ///< per piece, #P unit normals (into the fluid)
  std::vector<int> first_panel;                       ///< per piece, its first panel in the global numbering
  int panel_count = 0;                                ///< all pieces
};

/// A Green function over the panels of one section.
class GreenFunction {
 public:
  /// The frequency-independent data of a block of field points (rows of the influence matrices).
  struct Rows {
    virtual ~Rows() = default;
    std::vector<Eigen::Vector2d> points;  ///< the field points
  };
  virtual ~GreenFunction() = default;
  /// Its name ("deep water").
  virtual std::string name() const = 0;
  /// The instruction set the kernels resolved to (the dense algebra and the incident-wave moments use it too).
  virtual KernelIsa isa() const = 0;
  /// Frequency-independent stage of a block of field points.
  /// @param[in] points field points (z <= 0) @param[in] self per point, the global panel it is the midpoint of, or -1
  virtual std::unique_ptr<Rows> rows(std::vector<Eigen::Vector2d> points, const std::vector<int>& self) const = 0;
  /// Prepare the frequency-dependent data at wave number K (> 0) for the following calls of wave_rows.
  virtual void set_wave_number(double K) = 0;
  /// Rows [row0, row0 + rows.points.size()) of S (Int G ds per panel) and A (Int dG/dn_q ds per panel), every
  /// column written. @param[in] rows from rows() @param[in] row0 first row @param[out] A, S influence matrices
  virtual void wave_rows(const Rows& rows, int row0, detail::SplitRows& A, detail::SplitRows& S) const = 0;
};

/// The Green function of a kind over a section's panels. @param[in] kind @param[in] pieces panels
/// @param[in] isa requested instruction set of the kernels
std::unique_ptr<GreenFunction> make_green_function(GreenFunctionKind kind, const PanelledPieces& pieces, KernelIsa isa);

}  // namespace driftstrip
