#pragma once
/// Scene points above a fitted model: an object of the model's cross-section but taller (a cup 1.5
/// times larger, whose wall the partial model of the small cup fits as well as the small cup's own)
/// leaves scan points over the model's footprint higher than anything the model has. The mean
/// square errors of the fit cannot see them (ICP matches the model's points to the scene, not the
/// scene's to the model); this counts them. The scan frame's z axis is up (the upright fit's), the
/// fit's height kept from a support of known height, so the model's top is where the object's must
/// be. MuJoCo-free: clouds in, counts out.
#include <cstddef>

#include "clever/core/types.h"
#include "clever/perception/point_cloud.h"

namespace clever::perception {

struct AboveModelParams {
  /// A scene point stands over the model when it lies within this of one of the model's points
  /// horizontally (their columns: a few times the scan's point spacing on the object, about 3 mm
  /// at 1 m for the head's laser) ...
  double column_radius_m = 0.01;
  /// ... and above it when it is higher than the model's highest point by more than this (four
  /// times the head laser's 5 mm range noise seen from 28-45 degrees above: about 3.5 mm
  /// vertically).
  double margin_m = 0.015;
  /// clever::InputError naming the field.
  void Validate() const;
};

struct AboveModelScore {
  std::size_t over = 0;   ///< scene points within a column of the model
  std::size_t above = 0;  ///< ... of which higher than the model's top by more than the margin
  /// above / over (0 when no scene point stands over the model).
  [[nodiscard]] double fraction() const {
    return over == 0 ? 0.0 : static_cast<double>(above) / static_cast<double>(over);
  }
};

/// The scene points (frame S, z up) over `model_O` placed at X_SO, and how many rise above it.
[[nodiscard]] AboveModelScore ScoreAboveModel(const PointCloud& model_O, const Transform& X_SO,
                                              const PointCloud& scene_S,
                                              const AboveModelParams& params);

}  // namespace clever::perception
