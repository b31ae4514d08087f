// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/section/green_function.h"

#include <stdexcept>

#include "solver/section/detail/dense_kernels.h"
#include "solver/section/detail/panel_rows.h"

namespace driftstrip {
namespace {

/// The deep-water pulsating source G = log(r1/r3) + W (docs/theory.md section 2): the closed-form panel
/// integrals of detail/panel_rows.h, the geometry stage (logs and angles per node) cached per block of rows,
/// the wave stage (E1 per node) per frequency.
class DeepWaterGreenFunction final : public GreenFunction {
 public:
  struct DeepRows final : Rows {
    int node_stride = 0, panel_stride = 0;    ///< total nodes, total panels
    std::vector<double> half_log_r3, arg_mZ;  ///< rows x nodes
    std::vector<double> sg, dg;               ///< rows x panels
  };

  DeepWaterGreenFunction(const PanelledPieces& p, KernelIsa isa) : first_panel_(p.first_panel), panel_count_(p.panel_count) {
    for (std::size_t pc = 0; pc < p.nodes.size(); ++pc) {
      node_offset_.push_back(total_nodes_);
      total_nodes_ += static_cast<int>(p.nodes[pc].size());
      frames_.push_back(detail::make_frames(p.nodes[pc], p.normals[pc], isa));
    }
    waves_.resize(frames_.size());
  }

  std::string name() const override { return "deep water"; }
  KernelIsa isa() const override { return frames_.front().isa; }

  std::unique_ptr<Rows> rows(std::vector<Eigen::Vector2d> points, const std::vector<int>& self) const override {
    auto b = std::make_unique<DeepRows>();
    b->points = std::move(points);
    b->node_stride = total_nodes_;
    b->panel_stride = panel_count_;
    const std::size_t R = b->points.size();
    b->half_log_r3.resize(R * b->node_stride);
    b->arg_mZ.resize(R * b->node_stride);
    b->sg.resize(R * b->panel_stride);
    b->dg.resize(R * b->panel_stride);
    for (std::size_t r = 0; r < R; ++r)
      for (std::size_t pc = 0; pc < frames_.size(); ++pc) {
        const int j0 = first_panel_[pc];
        const int sp = (self[r] >= j0 && self[r] < j0 + frames_[pc].panel_count()) ? self[r] - j0 : -1;
        const std::size_t no = r * b->node_stride + node_offset_[pc], po = r * b->panel_stride + j0;
        detail::geometry_row(frames_[pc], b->points[r], sp, &b->half_log_r3[no], &b->arg_mZ[no], &b->sg[po], &b->dg[po]);
      }
    return b;
  }

  void set_wave_number(double K) override {
    for (std::size_t pc = 0; pc < frames_.size(); ++pc) waves_[pc] = detail::make_wave(frames_[pc], K);
  }

  void wave_rows(const Rows& rows, int row0, detail::SplitRows& A, detail::SplitRows& S) const override {
    const auto& b = static_cast<const DeepRows&>(rows);
    for (std::size_t r = 0; r < b.points.size(); ++r) {
      const int i = row0 + static_cast<int>(r);
      for (std::size_t pc = 0; pc < frames_.size(); ++pc) {
        const int j0 = first_panel_[pc];
        const std::size_t no = r * b.node_stride + node_offset_[pc], po = r * b.panel_stride + j0;
        detail::wave_row(frames_[pc], waves_[pc], b.points[r], &b.half_log_r3[no], &b.arg_mZ[no], &b.sg[po], &b.dg[po],
                         S.row_re(i) + j0, S.row_im(i) + j0, A.row_re(i) + j0, A.row_im(i) + j0);
      }
    }
  }

 private:
  std::vector<detail::PolylineFrames> frames_;  ///< per piece
  std::vector<detail::PolylineWave> waves_;     ///< per piece, at the last set_wave_number
  std::vector<int> node_offset_;                ///< per piece, first node in the row arrays
  std::vector<int> first_panel_;
  int total_nodes_ = 0, panel_count_ = 0;
};

}  // namespace

std::unique_ptr<GreenFunction> make_green_function(GreenFunctionKind kind, const PanelledPieces& pieces, KernelIsa isa) {
  switch (kind) {
    case GreenFunctionKind::DeepWater:
      return std::make_unique<DeepWaterGreenFunction>(pieces, isa);
  }
  throw std::invalid_argument("make_green_function: unknown kind");
}

}  // namespace driftstrip
