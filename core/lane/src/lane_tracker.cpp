#include "surround/lane/lane_tracker.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <deque>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "surround/lane/ground_homography.hpp"
#include "surround/lane/lane_kalman.hpp"
#include "surround/lane/marking_accumulator.hpp"
#include "surround/lane/marking_classifier.hpp"
#include "surround/lane/road_model.hpp"
#include "surround/lane/steerable_filter.hpp"
#include "surround/lane/vanishing_point.hpp"

namespace surround::lane {
namespace {

using Clock = std::chrono::steady_clock;

// Slots of the four boundaries, left to right.
enum Slot : int { kLeftLeft = 0, kLeft = 1, kRight = 2, kRightRight = 3, kSlots = 4 };
constexpr BoundaryPosition kSlotPosition[kSlots] = {BoundaryPosition::kLeftOfLeftLane, BoundaryPosition::kEgoLeft,
                                                    BoundaryPosition::kEgoRight, BoundaryPosition::kRightOfRightLane};

constexpr double kMaxSpeed = 100.0;     // [m/s] sanity gate on the ego speed
constexpr double kMaxYawRate = 3.0;     // [rad/s] sanity gate on the yaw rate
constexpr double kMaxDt = 5.0;          // [s] a longer gap starts the tracks afresh
constexpr double kGateChi2 = 30.0;      // squared Mahalanobis gate of an ego measurement (5 dof, generous)
constexpr int kVanishingPointFrames = 15;
constexpr int kInitialHypotheses = 8;
constexpr double kMaxCompletionHeading = 0.1;  // [-] |dX/dZ| of a boundary a one-sided first fit is completed from
constexpr double kBendGain = 1.2;       // a first fit keeps its curvature only with this much more inlier weight
constexpr double kVpConsensus = 0.02;   // [-] vanishing points closer than this share of the width agree
constexpr double kMinSlopeSpan = 12.0;  // [m] z extent of an outer boundary's inliers that measures its slope
constexpr int kConfirmFrames = 5;       // frames a track must last before its lanes refine the vanishing point
constexpr std::size_t kWidthHistory = 21;  // lane widths measured with both ego sides that the width prior draws on
constexpr double kWidthConsensus = 0.15;   // [m] measured widths closer than this agree
constexpr int kMinWidthVotes = 5;          // agreeing widths needed before they replace track.prior_lane_width
constexpr double kInferMinDistance = 0.9;  // [m] half a car's width: a seen boundary nearer the camera is under the
                                           // vehicle (it straddles the line), so which lane it drives in is open

// The largest group of recent estimates within `radius` of one of them (by `distance`), averaged: the
// robust mean the vanishing point and the lane-width prior are taken as. The first largest group wins
// ties; `values` must not be empty.
template <typename T>
struct Consensus {
  T mean;
  int count = 0;
};

template <typename T, typename Distance>
Consensus<T> consensus(const std::deque<T>& values, double radius, const T& zero, Distance distance) {
  Consensus<T> best{values.front(), 0};
  for (const T& c : values) {
    int count = 0;
    T sum = zero;
    for (const T& q : values) {
      if (distance(q, c) <= radius) {
        ++count;
        sum += q;
      }
    }
    if (count > best.count) best = {sum / count, count};
  }
  return best;
}

// An outer boundary relative to its ego neighbour: X_outer(z) = X_ego(z) -+ (d + e z).
struct OuterBoundary {
  bool active = false;
  double d = 3.6;         // [m] adjacent lane width at z = 0
  double e = 0.0;         // [-] its change per metre
  double var_d = 0.25;    // [m^2]
  double var_e = 0.0025;  // [-] scatter of the measured e about the filtered one (low-passed squared innovation)
  // The width's change per metre travelled used to predict d: a narrowing (e < 0: the lane tapers onto the ego
  // boundary, which only a track can follow below track.min_lane_width) that stands out of its own scatter.
  // Else 0: a widening lane stays wider than a new lane and is re-found by the search, and a slope pulled
  // about by vehicles' edges must not carry d away.
  double taper() const { return e < -2.0 * std::sqrt(var_e) ? e : 0.0; }
};

struct SlotState {
  double confidence = 0;
  double last_seen = -1e9;  // [s] last fitted
  double last_held = -1e9;  // [s] last held without a fit (marking.hold_ego_travel, marking.hold_hidden_travel)
  bool seen_this_frame = false;
  MarkingTypeFilter marking;
  BoundaryFit fit;  // this frame's fit (valid or not)
};

// [-] weight of one frame's evidence in a boundary's confidence (exponential smoothing).
constexpr double kFrameConfidenceWeight = 0.3;

struct Candidate {
  double x, z, w;
  // [grey levels] how much brighter the smoothed IPM is at the candidate than the brighter of its two sides at
  // 2.5 sigma_px (the stripe test of find_candidates); -1 when a side lies off the IPM (not tested).
  double side_contrast = -1.0;
};

class LaneTrackerImpl final : public LaneTracker {
 public:
  LaneTrackerImpl(const LaneParams& p, std::optional<camera::PinholeCamera> cam)
      : p_(p), given_(std::move(cam)), bank_(p.filter.sigma_px), kf_(p.track), rng_(p.fit.seed) {}

  using LaneTracker::process;
  Result<LaneFrameOutput> process(const cv::Mat& bgr, TimestampNs t, std::optional<double> ego_speed,
                                  std::optional<double> yaw_rate, const std::vector<VehicleBox>& vehicle_boxes) override;
  void reset_tracks() override {
    kf_.reset();
    for (auto& s : slots_) s = SlotState{};
    outer_[0] = outer_[1] = OuterBoundary{};
    evidence_.clear_all();
    has_time_ = false;
    tracked_frames_ = 0;
  }
  std::optional<camera::PinholeCamera> camera() const override { return camera_; }
  cv::Mat last_ipm() const override { return ipm_grey_; }
  std::optional<double> measured_lane_width() const override;
  cv::Mat last_ridge() const override { return ridge_; }

 private:
  Status update_camera(const cv::Mat& bgr);
  void find_candidates();
  int remove_vehicle_candidates(const VehicleMask& mask, const std::vector<VehicleBox>& boxes, LaneFrameOutput& out);
  bool alive(int slot, double now) const {
    return now - std::max(slots_[slot].last_seen, slots_[slot].last_held) <= p_.track.max_coast;
  }
  bool hold_ego_side(int slot, const MarkingProfileFeatures& f, double now);
  bool initialise_ego(double now, const std::vector<VehicleBox>& boxes);
  bool centre_on_lead_vehicle(RoadFit& fit, const std::vector<VehicleBox>& boxes) const;
  std::optional<Eigen::Vector2d> lead_vehicle(const std::vector<VehicleBox>& boxes) const;
  void complete_lane(RoadFit& fit, double prior_width);
  void track_ego(double now);
  void track_outer(double now);
  void check_lane_change(LaneFrameOutput& out);
  void classify_markings(const VehicleMask& mask, double now);
  void refine_vanishing_point();
  void add_vanishing_point(const Eigen::Vector2d& vp);
  void add_lane_width();
  void output(LaneFrameOutput& out) const;

  double slot_x(int slot, double z) const;
  BoundaryFit slot_fit_model(int slot) const;  // a, b of the tracked boundary with the shared C
  void gate_candidates(std::vector<MarkingPoint>& pts, const std::array<bool, kSlots>& use, double gate) const;
  RansacOptions ransac_options() const;

  LaneParams p_;
  std::optional<camera::PinholeCamera> given_;
  std::optional<camera::PinholeCamera> camera_;
  std::optional<IpmMapper> mapper_;
  SteerableFilterBank bank_;
  LaneKalmanFilter kf_;
  std::mt19937 rng_;

  std::optional<Eigen::Vector2d> vp_;      // estimated vanishing point [px]
  std::deque<Eigen::Vector2d> vp_history_;  // recent estimates [px]
  std::deque<double> width_history_;        // [m] recent ego lane widths seen with both sides (kept over resets)
  Eigen::Vector2d vp_used_{0, 0};          // the one the current camera was built with
  int vp_frames_ = 0;
  int frame_ = 0;
  int tracked_frames_ = 0;  // consecutive frames with an ego track
  bool ego_inferred_ = false;  // this frame's first fit placed an ego side from the lead vehicle, not from paint

  bool has_time_ = false;
  TimestampNs last_t_ = 0;
  double speed_ = 0, yaw_rate_ = 0, dt_ = 0;

  cv::Mat ipm_bgr_, ipm_grey_, ipm_smooth_, ridge_;
  SteerableResponses resp_;
  std::vector<Candidate> cands_;
  std::array<SlotState, kSlots> slots_;
  MarkingEvidence evidence_;  // marking samples along the road per slot (moves with slots_ on a lane change)
  MarkingProfile frame_profile_;  // scratch: one boundary's samples this frame
  OuterBoundary outer_[2];  // [0] left of the left lane, [1] right of the right lane
  double ego_fit_C_ = 0;
  double camera_x_ = 0;     // [m] lateral position of the camera
  double camera_z_ = 1.5;   // [m] longitudinal position of the camera
};

RansacOptions LaneTrackerImpl::ransac_options() const {
  RansacOptions o;
  o.iterations = p_.fit.ransac_iterations;
  o.tolerance = p_.fit.inlier_tolerance;
  o.min_inliers = p_.fit.min_inliers;
  o.min_length = p_.fit.min_length;
  o.max_slope = 0.5;
  o.max_curvature = 0.01;
  return o;
}

Status LaneTrackerImpl::update_camera(const cv::Mat& bgr) {
  if (given_) {
    const auto& in = given_->intrinsics();
    if (in.width_px != bgr.cols || in.height_px != bgr.rows) {
      return invalid_argument("lane: the image is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                              " px but the calibration is for " + std::to_string(in.width_px) + "x" +
                              std::to_string(in.height_px) + "; give the calibration of this camera or none");
    }
    if (!camera_) {
      camera_ = given_;
      vp_used_ = forward_vanishing_point(*camera_);
      vp_ = vp_used_;
    }
  } else if (camera_ && (camera_->intrinsics().width_px != bgr.cols || camera_->intrinsics().height_px != bgr.rows)) {
    camera_.reset();  // a new image size: start the estimate again
    mapper_.reset();
    vp_.reset();
    vp_history_.clear();
    width_history_.clear();
    vp_frames_ = 0;
  }
  const bool estimate = !given_ || p_.calibration.refine_with_calibration;
  if (!given_ && !camera_) {
    camera::Intrinsics in;
    in.width_px = bgr.cols;
    in.height_px = bgr.rows;
    in.fx_px = in.fy_px = p_.calibration.default_focal_ratio * bgr.cols;
    in.cx_px = 0.5 * bgr.cols;
    in.cy_px = 0.5 * bgr.rows;
    camera_ = camera_from_vanishing_point(in, p_.calibration.default_height, {in.cx_px, 0.45 * bgr.rows});
    vp_used_ = forward_vanishing_point(*camera_);
  }
  // Image-based vanishing point for the first frames, and whenever no ego lane is tracked.
  if (estimate && !given_ && (vp_frames_ < kVanishingPointFrames || !kf_.initialised())) {
    if (auto vp = estimate_vanishing_point(bgr)) {
      add_vanishing_point(vp->point_px);
      ++vp_frames_;
    }
  }
  if (estimate && vp_ && (*vp_ - vp_used_).norm() > p_.calibration.rebuild_threshold_px) {
    camera_ = camera_from_vanishing_point(camera_->intrinsics(), camera_->extrinsics().height, *vp_);
    if (given_) {  // keep the calibration's mounting position
      camera::Extrinsics ex = given_->extrinsics();
      ex.pitch = camera_->extrinsics().pitch;
      ex.yaw = camera_->extrinsics().yaw;
      camera_ = camera::PinholeCamera(given_->intrinsics(), ex);
    }
    vp_used_ = *vp_;
    mapper_.reset();
  }
  if (!mapper_) {
    auto m = IpmMapper::create(*camera_, p_.ipm);
    if (!m.ok()) return m.status();
    mapper_ = std::move(*m);
    camera_x_ = camera_->extrinsics().lateral_offset;
    camera_z_ = camera_->extrinsics().forward_offset;
  }
  return Status::ok_status();
}

void LaneTrackerImpl::find_candidates() {
  cands_.clear();
  cv::blur(ipm_grey_, ipm_smooth_, cv::Size(3, 3));
  const int side = std::max(2, static_cast<int>(std::lround(2.5 * p_.filter.sigma_px)));  // [px]
  const double min_contrast = p_.filter.min_side_contrast;
  const double min_r = p_.filter.min_ridge_response;
  const double rx = p_.ipm.resolution_x, rz = p_.ipm.resolution_z;
  const cv::Mat& valid = mapper_->valid_mask();
  for (int j = 0; j < ridge_.rows; ++j) {
    const float* r = ridge_.ptr<float>(j);
    const std::uint8_t* ok = valid.ptr<std::uint8_t>(j);
    const double z = mapper_->z_of_row(j);
    const std::uint8_t* g = ipm_smooth_.ptr<std::uint8_t>(j);
    for (int i = 2; i + 2 < ridge_.cols; ++i) {
      const float v = r[i];
      if (v < min_r || v < r[i - 1] || v <= r[i + 1] || !ok[i]) continue;
      // A stripe: brighter than the road on both sides (a step edge has one side as bright).
      double contrast = -1.0;  // [grey levels]
      if (i - side >= 0 && i + side < ridge_.cols) {
        contrast = static_cast<double>(g[i]) - static_cast<double>(std::max(g[i - side], g[i + side]));
        if (contrast < min_contrast) continue;
      }
      // Orientation gate: the stripe runs along theta_max; (cos, sin) of it in (x, z) metres.
      const float gxx = resp_.gxx.at<float>(j, i), gyy = resp_.gyy.at<float>(j, i), gxy = resp_.gxy.at<float>(j, i);
      const double th = SteerableFilterBank::max_response_angle(gxx, gyy, gxy);
      const double dx = std::cos(th) * rx, dz = std::sin(th) * rz;
      if (std::abs(dx) > p_.filter.max_marking_slope * std::abs(dz)) continue;
      // Sub-pixel peak along x.
      const double den = r[i - 1] - 2.0 * v + r[i + 1];
      const double off = den < 0 ? 0.5 * (r[i - 1] - r[i + 1]) / den : 0.0;
      cands_.push_back({mapper_->x_of_col(i + off), z, v, contrast});
    }
  }
}

// Section 5.4.1: each candidate is mapped into the image by Eq. 5.7 and dropped when its n x n
// rectangle overlaps a vehicle box (Eq. 5.8). With mask_ridge, candidates on IPM cells whose pixel lies
// in a box go too, and the ridge there is zeroed for the marking stage. Candidates are taken from the
// unmasked ridge first, so the mask's border makes no new local maxima. Returns the number removed.
int LaneTrackerImpl::remove_vehicle_candidates(const VehicleMask& mask, const std::vector<VehicleBox>& boxes,
                                               LaneFrameOutput& out) {
  if (mask.empty()) return 0;
  // The ground-contact geometry for the diagnosis (and the mask itself when vehicle_mask.ground_contact is on).
  VehicleMaskParams contact_params = p_.vehicle_mask;
  contact_params.ground_contact = true;
  auto contact_mask =
      VehicleMask::create(boxes, contact_params, GroundContact{vp_used_, camera_->extrinsics().height});
  const VehicleMask& used = p_.vehicle_mask.ground_contact && contact_mask.ok() ? *contact_mask : mask;
  // The fringe (session 8): the boxes grown by fringe_px, where a candidate must be a bright bar to stay.
  std::optional<VehicleMask> fringe;
  if (p_.vehicle_mask.fringe_px > 0.0) {
    VehicleMaskParams fringe_params = p_.vehicle_mask;
    fringe_params.ground_contact = false;
    fringe_params.box_margin_px += p_.vehicle_mask.fringe_px;
    auto grown = VehicleMask::create(boxes, fringe_params);
    if (grown.ok()) fringe = std::move(*grown);
  }
  cv::Mat ipm_mask;
  if (p_.vehicle_mask.mask_ridge) {
    const cv::Mat image_mask = mask.image_mask(cv::Size(camera_->intrinsics().width_px, camera_->intrinsics().height_px));
    mapper_->warp(image_mask, ipm_mask);
    cv::threshold(ipm_mask, ipm_mask, 127, 255, cv::THRESH_BINARY);
  }
  // One projection per candidate serves the diagnosis (every candidate), the mask and the fringe.
  enum class Where : std::uint8_t { kKeep, kRemove, kFringe };
  std::vector<Where> where(cands_.size(), Where::kKeep);
  std::vector<double> reference;  // [grey levels] side contrasts of the candidates outside every grown box
  for (std::size_t k = 0; k < cands_.size(); ++k) {
    const Candidate& c = cands_[k];
    const std::optional<Eigen::Vector2d> uv = mapper_->image_of_ground(c.x, c.z);  // Eq. 5.7
    if (uv && contact_mask.ok() && contact_mask->in_contact_triangle(*uv)) {
      out.beside_vehicle_points.emplace_back(c.x, c.z);
    }
    if (!ipm_mask.empty()) {
      const int i = std::clamp(static_cast<int>(std::lround(mapper_->col_of_x(c.x))), 0, ipm_mask.cols - 1);
      const int j = std::clamp(static_cast<int>(std::lround(mapper_->row_of_z(c.z))), 0, ipm_mask.rows - 1);
      if (ipm_mask.at<std::uint8_t>(j, i)) { where[k] = Where::kRemove; continue; }
    }
    if (!uv) continue;
    if (used.covers_marking(*uv)) { where[k] = Where::kRemove; continue; }  // Eq. 5.8
    if (!fringe) continue;
    if (fringe->covers_marking(*uv)) {
      where[k] = Where::kFringe;
    } else if (c.side_contrast >= 0.0 && c.side_contrast >= p_.filter.min_side_contrast) {
      reference.push_back(c.side_contrast);
    }
  }
  // The fringe's bar threshold: absolute (session 8) or relative to this frame's own paint contrast.
  std::optional<double> threshold;  // [grey levels]; nullopt: the fringe removes nothing this frame
  if (p_.vehicle_mask.fringe_relative_contrast > 0.0) {
    constexpr std::size_t kMinReference = 8;
    if (reference.size() >= kMinReference) {
      const auto q = static_cast<std::size_t>(
          std::lround(p_.vehicle_mask.fringe_reference_quantile * static_cast<double>(reference.size() - 1)));
      std::nth_element(reference.begin(), reference.begin() + static_cast<std::ptrdiff_t>(q), reference.end());
      threshold = p_.vehicle_mask.fringe_relative_contrast * reference[q];
    }
  } else {
    threshold = p_.vehicle_mask.fringe_side_contrast;
  }
  const std::size_t before = cands_.size();
  std::size_t kept = 0;
  for (std::size_t n = 0; n < cands_.size(); ++n) {
    const Candidate& c = cands_[n];
    const bool removed = where[n] == Where::kRemove ||
                         (where[n] == Where::kFringe && threshold && (c.side_contrast < 0.0 || c.side_contrast < *threshold));
    if (!removed) cands_[kept++] = c;
  }
  cands_.resize(kept);
  if (contact_mask.ok()) out.candidates_beside_vehicles = static_cast<int>(out.beside_vehicle_points.size());
  if (!ipm_mask.empty()) ridge_.setTo(0.0f, ipm_mask);
  return static_cast<int>(before - cands_.size());
}

double LaneTrackerImpl::slot_x(int slot, double z) const {
  switch (slot) {
    case kLeft: return kf_.left_x(z);
    case kRight: return kf_.right_x(z);
    case kLeftLeft: return kf_.left_x(z) - (outer_[0].d + outer_[0].e * z);
    default: return kf_.right_x(z) + (outer_[1].d + outer_[1].e * z);
  }
}

BoundaryFit LaneTrackerImpl::slot_fit_model(int slot) const {
  BoundaryFit f;
  f.a = slot_x(slot, 0.0);
  f.b = slot_x(slot, 1.0) - f.a - kf_.state()(kCurvature);
  return f;
}

void LaneTrackerImpl::gate_candidates(std::vector<MarkingPoint>& pts, const std::array<bool, kSlots>& use,
                                      double gate) const {
  pts.clear();
  for (const Candidate& c : cands_) {
    int best = -1;
    double best_d = gate;
    for (int s = 0; s < kSlots; ++s) {
      if (!use[s]) continue;
      const double d = std::abs(c.x - slot_x(s, c.z));
      if (d < best_d) {
        best_d = d;
        best = s;
      }
    }
    if (best >= 0) pts.push_back({c.x, c.z, c.w, best});
  }
}

// A first fit with one ego boundary: the other one of the lane runs parallel to it, a lane width away, but
// its paint may show only part of the view (worn near the camera, hidden by a car, visible far away). The
// candidates over the whole IPM are histogrammed by their lateral offset from the found boundary; the
// best-supported offset within [min, max]_lane_width (closer to the prior width scores higher, as for the
// pairs) is gated tightly and fitted with the found boundary's curvature (Eq. 5.5). It is kept only when it
// passes the same tests as any boundary (fit.min_inliers over fit.min_length) and lies on its side of the
// camera.
void LaneTrackerImpl::complete_lane(RoadFit& fit, double prior_width) {
  const int known = fit.boundaries[0].valid ? 0 : 1, missing = 1 - known;
  const BoundaryFit& k = fit.boundaries[known];
  // Only from a boundary the vehicle drives along: steeper than a lane change's heading (lateral speed
  // ~1 m/s at >= 10 m/s), the found side is more likely a car's edge or another road's marking, and a lane
  // width laid off from it doubles the error.
  if (std::abs(k.b) > kMaxCompletionHeading) return;
  const double sign = missing == 1 ? 1.0 : -1.0;  // the missing side's direction from the known one
  const double bin = 0.1;                        // [m]
  const double w0 = p_.track.min_lane_width, w1 = p_.track.max_lane_width;
  const int nb = static_cast<int>(std::ceil((w1 - w0) / bin)) + 1;
  std::vector<double> hist(nb, 0.0);
  for (const Candidate& c : cands_) {
    const double w = sign * (c.x - k.x(c.z, fit.C));
    const int b = static_cast<int>(std::lround((w - w0) / bin));
    if (b >= 0 && b < nb) hist[b] += c.w;
  }
  const double min_peak = p_.fit.min_inliers * p_.filter.min_ridge_response;
  int best = -1;
  double best_score = 0;
  for (int b = 1; b + 1 < nb; ++b) {
    const double sm = 0.25 * hist[b - 1] + 0.5 * hist[b] + 0.25 * hist[b + 1];
    if (sm < min_peak) continue;
    const double w = w0 + b * bin;
    const double score = sm * (1.0 - 0.15 * std::abs(w - prior_width));
    if (score > best_score) {
      best_score = score;
      best = b;
    }
  }
  if (best < 0) return;
  const double width = w0 + best * bin;
  std::vector<MarkingPoint> pts;
  for (const Candidate& c : cands_) {
    const double w = sign * (c.x - k.x(c.z, fit.C));
    if (std::abs(w - width) < 2.0 * p_.fit.inlier_tolerance) pts.push_back({c.x, c.z, c.w, 0});
  }
  std::seed_seq seq{p_.fit.seed, kInitialHypotheses};
  std::mt19937 rng(seq);
  const RoadFit side = fit_road_model(pts, 1, ransac_options(), rng, fit.C);
  if (!side.valid) return;
  const BoundaryFit& m = side.boundaries[0];
  const double w = sign * (m.a - k.a);
  if (w < w0 || w > w1) return;
  if (sign * (m.x(camera_z_, fit.C) - camera_x_) <= 0.0) return;
  fit.boundaries[missing] = m;
}

// A first fit with both ego boundaries and a vehicle ahead in the ego lane: vehicles drive near the middle of
// their lane, so the lead vehicle's centre tells which side is off when the fitted lane is much wider on one
// side of it. In slow traffic the boundary beside a neighbouring car is hidden under it, and what the fit found
// is the car's body or sill, ~0.8 m too far out (CULane jam, docs/lanes.md); laid off from the paint on the
// other side, mirrored about the lead vehicle, it lands at the lane's own width, which no width measured on
// other roads gives. The lead vehicle is the widest box below the horizon whose bottom edge, as a ground line
// at that row (Eq. 5.7 inverted), covers the camera's lateral position, lies within fit.lead_vehicle_max_range
// and is at least fit.lead_vehicle_min_width wide (not a fragment of a car). Only its centre column is used:
// a detector's box often ends above the wheels, which puts it too far away, but the lane's centre line runs
// nearly along an image column ahead of the camera, so the column still gives the centre, and the sides are
// compared at the same row. Returns whether a side was replaced.
// lead_vehicle(): the lead vehicle's centre (x, z) [m] on the ground, chosen as described above.
std::optional<Eigen::Vector2d> LaneTrackerImpl::lead_vehicle(const std::vector<VehicleBox>& boxes) const {
  if (boxes.empty()) return std::nullopt;
  const double horizon = camera_->horizon_row_px();
  double lead_width_px = 0, lead_x = 0, lead_z = 0;  // [px], [m], [m]
  for (const VehicleBox& b : boxes) {
    const double v = b.top_px + b.height_px;  // [px] bottom row
    if (v <= horizon + 2.0 || b.width_px <= lead_width_px) continue;
    const auto gl = camera_->ground_point(b.left_px, v), gr = camera_->ground_point(b.left_px + b.width_px, v);
    const auto gc = camera_->ground_point(b.left_px + 0.5 * b.width_px, v);
    if (!gl || !gr || !gc) continue;
    if (gc->y() < p_.ipm.z_min || gc->y() > p_.fit.lead_vehicle_max_range) continue;
    if (gl->x() > camera_x_ || gr->x() < camera_x_) continue;  // not on the camera's path
    if (gr->x() - gl->x() < p_.fit.lead_vehicle_min_width) continue;
    lead_width_px = b.width_px;
    lead_x = gc->x();
    lead_z = gc->y();
  }
  if (lead_width_px <= 0) return std::nullopt;
  return Eigen::Vector2d(lead_x, lead_z);
}

bool LaneTrackerImpl::centre_on_lead_vehicle(RoadFit& fit, const std::vector<VehicleBox>& boxes) const {
  BoundaryFit& l = fit.boundaries[0];
  BoundaryFit& r = fit.boundaries[1];
  if (!l.valid || !r.valid) return false;
  const std::optional<Eigen::Vector2d> lead = lead_vehicle(boxes);
  if (!lead) return false;
  const double lead_x = lead->x(), lead_z = lead->y();  // [m]
  const double xl = l.x(lead_z, fit.C), xr = r.x(lead_z, fit.C);
  if (lead_x <= xl || lead_x >= xr) return false;  // the vehicle is not inside this lane
  const double offset = lead_x - 0.5 * (xl + xr);  // [m] of the vehicle from the fitted lane's centre
  if (std::abs(offset) <= p_.fit.lead_vehicle_max_offset) return false;
  // The side farther from the vehicle is replaced by the nearer one mirrored about the vehicle (parallel,
  // same curvature): the lane is 2 |lead_x - keep| wide.
  const bool replace_right = offset < 0;
  BoundaryFit keep = replace_right ? l : r;
  double C = fit.C;  // [1/m]
  // The joint fit's heading was shared with the replaced side (one lane heading for both, Eq. 5.5), i.e. pulled
  // by the car's edge, and the mirror copies it: the kept side's offset and heading are refitted to its own
  // paint, tightly gated (fit.lead_vehicle_refit_gate, 0.4 m), with the joint curvature held (refitting it too
  // bent correct sides: docs/lanes.md, session 8 second pass).
  if (p_.fit.lead_vehicle_refit_kept_side) {
    std::vector<MarkingPoint> pts;
    for (const Candidate& c : cands_) {
      if (std::abs(c.x - keep.x(c.z, fit.C)) < p_.fit.lead_vehicle_refit_gate) pts.push_back({c.x, c.z, c.w, 0});
    }
    std::seed_seq seq{p_.fit.seed, kInitialHypotheses + 1};
    std::mt19937 rng(seq);
    RansacOptions o = ransac_options();
    o.max_curvature = p_.fit.initial_max_curvature;
    const RoadFit own = fit_road_model(pts, 1, o, rng, fit.C);
    const double sign = replace_right ? -1.0 : 1.0;  // the kept side's direction from the camera
    if (own.valid && sign * (own.boundaries[0].x(camera_z_, own.C) - camera_x_) > 0.0) {
      keep = own.boundaries[0];
      C = own.C;
    }
  }
  BoundaryFit mirrored = keep;
  mirrored.a = keep.a + 2.0 * (lead_x - keep.x(lead_z, C));
  const double width = std::abs(mirrored.a - keep.a);
  if (width < p_.track.min_lane_width || width > p_.track.max_lane_width) return false;
  (replace_right ? r : l) = mirrored;
  (replace_right ? l : r) = keep;
  fit.C = C;
  return true;
}

// Finds the ego boundaries without a track: histograms of the candidates over x, sheared by a range of
// headings, give peaks; pairs of peaks straddling the camera with a plausible width (and single peaks,
// discounted) are ranked, and the best few are each gated and fitted (Eq. 5.5). The fit with the most
// inlier weight wins, so one wrong top hypothesis (a car's edge paired with a marking) does not leave
// the frame without lanes.
bool LaneTrackerImpl::initialise_ego(double now, const std::vector<VehicleBox>& boxes) {
  struct Hypothesis {
    double score, h, xl, xr;  // [-], [-] heading dx/dz, [m] x at z0 of each side (NaN: none)
  };
  const double bin = 0.1;  // [m]
  const int nb = static_cast<int>((p_.ipm.x_max - p_.ipm.x_min) / bin);
  const double z0 = p_.ipm.z_min, z1 = std::min(p_.ipm.z_max, p_.ipm.z_min + p_.fit.initial_search_length);
  std::vector<Hypothesis> hyps;
  std::vector<double> hist(nb);
  const double prior_width = measured_lane_width().value_or(p_.track.prior_lane_width);  // [m]
  for (double h = -0.15; h <= 0.1501; h += 0.025) {
    std::fill(hist.begin(), hist.end(), 0.0);
    for (const Candidate& c : cands_) {
      if (c.z < z0 || c.z > z1) continue;
      const int b = static_cast<int>((c.x - h * (c.z - z0) - p_.ipm.x_min) / bin);
      if (b >= 0 && b < nb) hist[b] += c.w;
    }
    std::vector<double> sm(nb, 0.0);
    for (int b = 1; b + 1 < nb; ++b) sm[b] = 0.25 * hist[b - 1] + 0.5 * hist[b] + 0.25 * hist[b + 1];
    const double min_peak = p_.fit.min_inliers * p_.filter.min_ridge_response;
    std::vector<std::pair<double, double>> peaks;  // (x at z0, value)
    for (int b = 1; b + 1 < nb; ++b) {
      if (sm[b] >= min_peak && sm[b] >= sm[b - 1] && sm[b] > sm[b + 1]) {
        peaks.push_back({p_.ipm.x_min + (b + 0.5) * bin, sm[b]});
      }
    }
    const double cx = camera_x_ + h * (camera_z_ - z0);
    for (const auto& [xl, vl] : peaks) {
      if (xl >= cx) continue;
      for (const auto& [xr, vr] : peaks) {
        if (xr <= cx) continue;
        const double w = xr - xl;
        if (w < p_.track.min_lane_width || w > p_.track.max_lane_width) continue;
        const double s = (vl + vr) * (1.0 - 0.15 * std::abs(w - prior_width));
        if (s > 0) hyps.push_back({s, h, xl, xr});
      }
    }
    // One side only: a peak within a lane width of the camera, scored at a discount.
    for (const auto& [x, v] : peaks) {
      if (std::abs(x - cx) > p_.track.max_lane_width * 0.75 || std::abs(x - cx) < 0.3) continue;
      hyps.push_back({0.6 * v, h, x < cx ? x : NAN, x > cx ? x : NAN});
    }
  }
  if (hyps.empty()) return false;
  std::sort(hyps.begin(), hyps.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.score > b.score; });
  // The best few distinct hypotheses (neighbouring headings give near copies of one hypothesis).
  auto same_side = [](double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || (!std::isnan(a) && !std::isnan(b) && std::abs(a - b) < 0.4);
  };
  std::vector<Hypothesis> tried;
  for (const Hypothesis& h : hyps) {
    if (static_cast<int>(tried.size()) >= kInitialHypotheses) break;
    bool dup = false;
    for (const Hypothesis& t : tried) dup = dup || (same_side(h.xl, t.xl) && same_side(h.xr, t.xr));
    if (!dup) tried.push_back(h);
  }
  const double gate = p_.fit.search_gate;
  RoadFit best_fit;
  double best_quality = 0;
  std::vector<MarkingPoint> pts;
  for (std::size_t k = 0; k < tried.size(); ++k) {
    const Hypothesis& hy = tried[k];
    // Each hypothesis draws from its own stream (seed, k): its fit depends on this frame's candidates
    // only, not on how many draws earlier frames or hypotheses took.
    std::seed_seq seq{p_.fit.seed, static_cast<int>(k)};
    std::mt19937 hyp_rng(seq);
    // Gate the candidates to the hypothesis' straight lines and fit Eq. 5.5.
    pts.clear();
    for (const Candidate& c : cands_) {
      const double grow = 1.0 + (c.z - z0) / 15.0;  // allow for curvature far away
      for (int s = 0; s < 2; ++s) {
        const double x0 = s == 0 ? hy.xl : hy.xr;
        if (std::isnan(x0)) continue;
        if (std::abs(c.x - (x0 + hy.h * (c.z - z0))) < gate * grow) pts.push_back({c.x, c.z, c.w, s});
      }
    }
    RansacOptions init_options = ransac_options();
    init_options.max_curvature = p_.fit.initial_max_curvature;
    RoadFit fit = fit_road_model(pts, 2, init_options, hyp_rng);
    // Occam: a straight road unless the bend explains clearly more paint (a bend fitted to one frame
    // often follows a car's edge beyond the marking's end).
    RoadFit straight = fit_road_model(pts, 2, init_options, hyp_rng, 0.0);
    auto weight_of = [](const RoadFit& f) {
      double w = 0;
      for (const auto& b : f.boundaries) w += b.valid ? b.inlier_weight : 0.0;
      return w;
    };
    if (straight.valid && weight_of(fit) < kBendGain * weight_of(straight)) fit = straight;
    if (!fit.valid) continue;
    BoundaryFit& l = fit.boundaries[0];
    BoundaryFit& r = fit.boundaries[1];
    if (l.valid && r.valid) {
      const double w = r.a - l.a;
      if (w < p_.track.min_lane_width || w > p_.track.max_lane_width) {
        (l.inlier_weight >= r.inlier_weight ? r : l).valid = false;  // keep the better-supported side
      }
    }
    // A side must lie on its side of the camera.
    if (l.valid && l.x(camera_z_, fit.C) >= camera_x_) l.valid = false;
    if (r.valid && r.x(camera_z_, fit.C) <= camera_x_) r.valid = false;
    double quality = (l.valid && r.valid) ? l.inlier_weight + r.inlier_weight
                                          : 0.6 * (l.valid ? l.inlier_weight : r.valid ? r.inlier_weight : 0.0);
    // The vehicle drives along its lane: the lane's heading against the vanishing point's road direction
    // (b = 0) is small, a lane change reaching ~0.05-0.1. A Gaussian prior on it ranks a pair of car edges
    // turned across the view below a lane seen along it.
    if (const double sigma = p_.fit.initial_heading_sigma; sigma > 0.0 && (l.valid || r.valid)) {
      const double h = (l.valid && r.valid) ? 0.5 * (l.b + r.b) : (l.valid ? l.b : r.b);
      quality *= std::exp(-0.5 * (h / sigma) * (h / sigma));
    }
    if (quality > best_quality) {
      best_quality = quality;
      best_fit = fit;
    }
  }
  if (best_quality <= 0) return false;
  if (p_.fit.complete_lane && best_fit.boundaries[0].valid != best_fit.boundaries[1].valid) {
    complete_lane(best_fit, prior_width);
  }
  // After completing: a side completed from the paint of the other may still be a car's edge.
  ego_inferred_ = p_.fit.lead_vehicle_centring && centre_on_lead_vehicle(best_fit, boxes);
  const RoadFit& fit = best_fit;
  const bool hl = fit.boundaries[0].valid, hr = fit.boundaries[1].valid;
  LaneMeasurement y;
  y << fit.boundaries[0].a, fit.boundaries[1].a, fit.boundaries[0].b, fit.boundaries[1].b, fit.C;
  kf_.initialise(y, hl, hr, measured_lane_width());
  ego_fit_C_ = fit.C;
  slots_[kLeft].fit = fit.boundaries[0];
  slots_[kRight].fit = fit.boundaries[1];
  for (int s : {kLeft, kRight}) {
    SlotState& st = slots_[s];
    st.marking.reset();
    evidence_.clear(s);
    st.seen_this_frame = st.fit.valid;
    st.confidence = 0;
    if (st.fit.valid) st.last_seen = now;
  }
  return true;
}

void LaneTrackerImpl::track_ego(double now) {
  std::vector<MarkingPoint> pts;
  // The gate widens with the lateral uncertainty.
  const double sigma = std::sqrt(kf_.covariance()(kPhi, kPhi));
  const double gate = std::clamp(p_.fit.search_gate * 0.6 + 2.0 * sigma, 0.3, 1.2 * p_.fit.search_gate + 0.3);
  std::array<bool, kSlots> use = {outer_[0].active, true, true, outer_[1].active};
  gate_candidates(pts, use, gate);
  std::vector<MarkingPoint> ego;
  for (const auto& q : pts) {
    if (q.boundary == kLeft || q.boundary == kRight) ego.push_back({q.x, q.z, q.weight, q.boundary - kLeft});
  }
  RoadFit fit = fit_road_model(ego, 2, ransac_options(), rng_);
  bool hl = fit.boundaries[0].valid, hr = fit.boundaries[1].valid;
  if (hl || hr) {
    LaneMeasurement y;
    y << fit.boundaries[0].a, fit.boundaries[1].a, fit.boundaries[0].b, fit.boundaries[1].b, fit.C;
    if (hl && hr) {
      const double w = y(kOffsetRight) - y(kOffsetLeft);
      if (w < p_.track.min_lane_width || w > p_.track.max_lane_width) hl = hr = false;
    }
    if ((hl || hr) && kf_.mahalanobis_squared(y, hl, hr) > kGateChi2) {
      // Keep the better-supported side only, if it alone agrees.
      const bool keep_left = fit.boundaries[0].inlier_weight >= fit.boundaries[1].inlier_weight;
      hl = hl && keep_left;
      hr = hr && !keep_left;
      if ((hl || hr) && kf_.mahalanobis_squared(y, hl, hr) > kGateChi2) hl = hr = false;
    }
    if (hl || hr) {
      kf_.update(y, hl, hr);
      ego_fit_C_ = fit.C;
    }
  }
  fit.boundaries[0].valid = hl;
  fit.boundaries[1].valid = hr;
  slots_[kLeft].fit = fit.boundaries[0];
  slots_[kRight].fit = fit.boundaries[1];
  slots_[kLeft].seen_this_frame = hl;
  slots_[kRight].seen_this_frame = hr;
  if (hl) slots_[kLeft].last_seen = now;
  if (hr) slots_[kRight].last_seen = now;
}

void LaneTrackerImpl::track_outer(double now) {
  const double C = kf_.state()(kCurvature);
  for (int side = 0; side < 2; ++side) {
    const int slot = side == 0 ? kLeftLeft : kRightRight;
    const int inner = side == 0 ? kLeft : kRight;
    const double sign = side == 0 ? -1.0 : 1.0;  // outward
    OuterBoundary& ob = outer_[side];
    SlotState& st = slots_[slot];
    st.fit = BoundaryFit{};
    // Inner boundary must be tracked (seen recently) for its neighbour to be searched.
    if (!alive(inner, now)) {
      ob.active = false;
      continue;
    }
    std::vector<MarkingPoint> pts;
    const double travelled = speed_ * dt_;  // [m]
    if (ob.active) {
      // The lane's width changes along the road by e per metre: after `travelled`, d is d + e travelled.
      ob.d += ob.taper() * travelled;
      const double gate = std::clamp(0.3 + 2.0 * std::sqrt(ob.var_d), 0.3, 1.0);
      for (const Candidate& c : cands_) {
        const double pred = slot_x(slot, c.z);
        const double inner_x = slot_x(inner, c.z);
        // Nearer the predicted outer line than the inner one (a tapering lane brings them close).
        const double out = sign * (c.x - inner_x);
        if (std::abs(c.x - pred) < gate && out > 0.5 * p_.track.min_tracked_lane_width &&
            std::abs(c.x - pred) < std::abs(c.x - inner_x)) {
          pts.push_back({c.x, c.z, c.w, 0});
        }
      }
    } else {
      // Search: histogram of the outward distance from the inner boundary.
      const double bin = 0.1;
      const int nb = static_cast<int>((p_.track.max_lane_width - p_.track.min_lane_width) / bin) + 1;
      std::vector<double> hist(nb, 0.0);
      for (const Candidate& c : cands_) {
        const double d = sign * (c.x - slot_x(inner, c.z));
        const int b = static_cast<int>((d - p_.track.min_lane_width) / bin);
        if (b >= 0 && b < nb) hist[b] += c.w;
      }
      int bb = -1;
      double bv = p_.fit.min_inliers * p_.filter.min_ridge_response;
      for (int b = 0; b < nb; ++b) {
        const double v = (b > 0 ? hist[b - 1] : 0) * 0.5 + hist[b] + (b + 1 < nb ? hist[b + 1] : 0) * 0.5;
        if (v > bv) {
          bv = v;
          bb = b;
        }
      }
      if (bb < 0) continue;
      const double d0 = p_.track.min_lane_width + (bb + 0.5) * bin;
      for (const Candidate& c : cands_) {
        const double d = sign * (c.x - slot_x(inner, c.z));
        if (std::abs(d - d0) < 0.5) pts.push_back({c.x, c.z, c.w, 0});
      }
    }
    RoadFit fit = fit_road_model(pts, 1, ransac_options(), rng_, C);
    if (!fit.valid) continue;
    const BoundaryFit& bf = fit.boundaries[0];
    const BoundaryFit inner_model = slot_fit_model(inner);
    const double d_meas = sign * (bf.a - inner_model.a);
    const double e_meas = sign * (bf.b - inner_model.b);
    if (d_meas > p_.track.max_lane_width || std::abs(e_meas) > p_.track.max_taper) continue;
    if (d_meas < p_.track.min_lane_width) {
      // Narrower than a new lane may be: only a tracked lane that narrows smoothly (a taper) keeps it.
      if (!ob.active || d_meas < p_.track.min_tracked_lane_width) continue;
      if (d_meas < ob.d - p_.track.max_taper * travelled - 2.0 * std::sqrt(ob.var_d)) continue;  // not smooth
    }
    const bool slope_seen = bf.z_max - bf.z_min >= kMinSlopeSpan;
    if (!ob.active) {
      // A short first piece says where the boundary is, not its slope: parallel to the inner one.
      const double z_c = 0.5 * (bf.z_min + bf.z_max);
      ob = slope_seen ? OuterBoundary{true, d_meas, e_meas, 0.05}
                      : OuterBoundary{true, sign * (bf.x(z_c, C) - inner_model.x(z_c, C)), 0.0, 0.05};
      st.marking.reset();
      evidence_.clear(slot);
      st.confidence = 0;
    } else {
      // Scalar Kalman update of d (random walk); e low-passed. A short piece of the boundary (the rest
      // hidden, e.g. by vehicles) fixes its position where it was seen, not its slope: then only d moves,
      // so that the measured distance holds at the piece's centre z_c.
      const double r = p_.track.meas_sigma_offset * p_.track.meas_sigma_offset * 2.0;
      const double k = ob.var_d / (ob.var_d + r);
      if (slope_seen) {
        ob.d += k * (d_meas - ob.d);
        ob.var_e = 0.9 * ob.var_e + 0.1 * (e_meas - ob.e) * (e_meas - ob.e);
        ob.e += 0.3 * (e_meas - ob.e);
      } else {
        const double z_c = 0.5 * (bf.z_min + bf.z_max);
        const double dist_meas = sign * (bf.x(z_c, C) - inner_model.x(z_c, C));
        ob.d += k * (dist_meas - ob.e * z_c - ob.d);
      }
      ob.var_d *= (1 - k);
    }
    st.fit = bf;
    st.seen_this_frame = true;
    st.last_seen = now;
  }
  for (int side = 0; side < 2; ++side) {
    OuterBoundary& ob = outer_[side];
    ob.var_d = std::min(1.0, ob.var_d + p_.track.sigma_width * p_.track.sigma_width * dt_ * 4.0);
    if (ob.active && !alive(side == 0 ? kLeftLeft : kRightRight, now)) ob.active = false;
  }
}

// Re-index when the camera has crossed a boundary: the boundaries shift by one slot.
void LaneTrackerImpl::check_lane_change(LaneFrameOutput& out) {
  const double m = p_.track.lane_change_margin;
  const double xl = kf_.left_x(camera_z_) - camera_x_, xr = kf_.right_x(camera_z_) - camera_x_;
  LaneState& l = kf_.mutable_state();
  LaneCovariance& P = kf_.mutable_covariance();
  const double W = l(kWidth);
  if (xl > m) {  // into the left lane: old left becomes the right boundary
    const double new_w = outer_[0].active ? outer_[0].d : W;
    const double right_a = l(kPhi) - 0.5 * W;
    const double b_l = l(kSlopeLeft);
    outer_[1] = OuterBoundary{true, W, l(kSlopeRight) - b_l, 0.05};
    l(kSlopeRight) = b_l;
    l(kSlopeLeft) = b_l - (outer_[0].active ? outer_[0].e : 0.0);
    l(kWidth) = new_w;
    l(kPhi) = right_a - 0.5 * new_w;
    slots_[kRightRight] = slots_[kRight];
    slots_[kRight] = slots_[kLeft];
    slots_[kLeft] = slots_[kLeftLeft];
    slots_[kLeftLeft] = SlotState{};
    outer_[0] = OuterBoundary{};
    evidence_.shift(-1);
    out.lane_change = -1;
  } else if (xr < -m) {  // into the right lane
    const double new_w = outer_[1].active ? outer_[1].d : W;
    const double left_a = l(kPhi) + 0.5 * W;
    const double b_r = l(kSlopeRight);
    outer_[0] = OuterBoundary{true, W, b_r - l(kSlopeLeft), 0.05};
    l(kSlopeLeft) = b_r;
    l(kSlopeRight) = b_r + (outer_[1].active ? outer_[1].e : 0.0);
    l(kWidth) = new_w;
    l(kPhi) = left_a + 0.5 * new_w;
    slots_[kLeftLeft] = slots_[kLeft];
    slots_[kLeft] = slots_[kRight];
    slots_[kRight] = slots_[kRightRight];
    slots_[kRightRight] = SlotState{};
    outer_[1] = OuterBoundary{};
    evidence_.shift(+1);
    out.lane_change = +1;
  } else {
    return;
  }
  // The shuffled state is less certain than the filtered one.
  P(kPhi, kPhi) += 0.1;
  P(kWidth, kWidth) += 0.1;
  P(kSlopeLeft, kSlopeLeft) += 1e-4;
  P(kSlopeRight, kSlopeRight) += 1e-4;
}

// The marking pattern along each tracked boundary (z_min .. marking.z_max of the IPM). A sample outside the
// image or the IPM, or whose image point lies in a vehicle box given this frame, is unknown (not a gap):
// see marking_classifier.hpp. A frame whose observed evidence cannot tell keeps the filtered type. With odometry
// the type is voted on the evidence accumulated along the road (marking_accumulator.hpp); the confidence
// reads this frame's profile alone.
void LaneTrackerImpl::classify_markings(const VehicleMask& mask, double now) {
  const int r_far = std::max(0, static_cast<int>(std::lround(mapper_->row_of_z(p_.marking.z_max))));
  const int r_near = ridge_.rows - 1;
  const int half = std::max(1, static_cast<int>(std::lround(0.1 / p_.ipm.resolution_x)));
  const cv::Mat& valid = mapper_->valid_mask();
  std::vector<float>& profile = frame_profile_.responses;
  std::vector<std::uint8_t>& observed = frame_profile_.observed;
  std::vector<std::uint8_t>& clean = frame_profile_.clean;
  const bool accumulate = evidence_.accumulating();
  const int guard = static_cast<int>(std::ceil(3.0 * p_.filter.sigma_px));  // the ridge filter's radius [px]
  // The filter's support around a sample lies in the valid IPM when the corners of its square do (the valid
  // area is the image's convex footprint; beyond the IPM's first and last rows the filter replicates them).
  auto support_valid = [&](int j, int c) {
    const int j0 = std::max(0, j - guard), j1 = std::min(valid.rows - 1, j + guard);
    if (c - guard < 0 || c + guard >= valid.cols) return false;
    return valid.at<std::uint8_t>(j0, c - guard) && valid.at<std::uint8_t>(j0, c + guard) &&
           valid.at<std::uint8_t>(j1, c - guard) && valid.at<std::uint8_t>(j1, c + guard);
  };
  const int far_guard = static_cast<int>(std::lround(p_.marking.far_guard / p_.ipm.resolution_z));  // [rows]
  std::vector<std::uint8_t> boxed_at;  // samples under a vehicle box (accumulating only)
  frame_profile_.z_first = mapper_->z_of_row(r_far);
  frame_profile_.step = -p_.ipm.resolution_z;  // rows run far to near
  for (int s = 0; s < kSlots; ++s) {
    SlotState& st = slots_[s];
    const bool tracked = (s == kLeft || s == kRight) ? kf_.initialised() : outer_[s == kLeftLeft ? 0 : 1].active;
    if (!tracked) continue;
    profile.clear();
    observed.clear();
    clean.clear();
    boxed_at.clear();
    for (int j = r_far; j <= r_near; ++j) {
      const double z = mapper_->z_of_row(j);
      const double x = slot_x(s, z);
      const int c = static_cast<int>(std::lround(mapper_->col_of_x(x)));
      bool seen = c - half >= 0 && c + half < ridge_.cols && valid.at<std::uint8_t>(j, c);
      bool boxed = false;
      if (seen && !mask.empty()) {
        const std::optional<Eigen::Vector2d> uv = mapper_->image_of_ground(x, z);  // Eq. 5.7
        boxed = uv && mask.covers_pixel(*uv);
        seen = uv && !boxed;
      }
      if (accumulate) boxed_at.push_back(boxed ? 1 : 0);
      float m = 0;
      if (seen) {
        const float* r = ridge_.ptr<float>(j);
        for (int i = c - half; i <= c + half; ++i) m = std::max(m, r[i]);
      }
      profile.push_back(m);
      observed.push_back(seen ? 1 : 0);
      if (accumulate) clean.push_back(seen && support_valid(j, c) ? 1 : 0);
    }
    // Farther than a stretch under a vehicle box (lower indices: rows run far to near), marking.far_guard more is not
    // written into the evidence: there each IPM row takes an image row spanning ~0.5 m of road, so it carries the
    // box's edge, a short piece of "paint" written anew each frame as the vehicle moves along.
    if (accumulate && far_guard > 0) {
      for (int i = 0; i < static_cast<int>(clean.size()); ++i) {
        if (!boxed_at[static_cast<std::size_t>(i)]) continue;
        for (int k = std::max(0, i - guard - far_guard); k < i; ++k) clean[static_cast<std::size_t>(k)] = 0;
      }
    }
    // Rows run far to near; the classifier reads the profile in either order alike.
    const MarkingProfileFeatures f =
        marking_features(profile, observed, p_.ipm.resolution_z, p_.marking, p_.filter.min_ridge_response);
    const bool ego = s == kLeft || s == kRight;
    const bool held = ego && hold_ego_side(s, f, now);  // its confidence is then set
    if (f.observed_length <= 0) continue;
    const MarkingProfile& evidence =
        evidence_.vote_profile(s, frame_profile_, p_.marking, guard);
    const MarkingProfileFeatures fv =
        &evidence == &frame_profile_ ? f : profile_features(evidence, p_.marking, p_.filter.min_ridge_response);
    if (auto vote = vote_marking(fv, p_.marking, p_.filter.min_ridge_response)) {
      st.marking.update(*vote, p_.marking.smoothing);
    } else if (!st.marking.started()) {
      st.marking.update(classify_marking(fv, p_.marking, p_.filter.min_ridge_response), p_.marking.smoothing);
    }
    // Confidence: low-pass of this frame's support (painted share and fit length). An outer boundary without a
    // fit whose predicted line still runs over a painted run as long as a fit needs (between dashes) keeps some
    // support, and while it is unseen for less than marking.max_hidden_travel, a frame that could observe only
    // part of it (out of the image, under vehicles) weighs only that share: what was not observable is no
    // evidence that it is gone. Not for the ego boundaries: in dense traffic (the vehicle ahead hides them for
    // long) the frames this added were ~45 cm off at 20 m, four times the others (docs/lanes.md); an ego side is
    // held only while the other side is fitted (hold_ego_side).
    if (held) continue;
    double q = 0, weight = kFrameConfidenceWeight;
    const bool outer = !ego;
    const double unseen_travel = (now - st.last_seen) * std::abs(speed_);  // [m] since its last fit
    if (st.seen_this_frame) {
      const double span = (p_.ipm.z_max - p_.ipm.z_min);
      const double len = std::clamp((st.fit.z_max - st.fit.z_min) / (0.5 * span), 0.0, 1.0);
      q = std::clamp(0.5 + 0.5 * len + f.coverage, 0.0, 1.0);
    } else if (outer) {
      if (f.peak_response >= p_.filter.min_ridge_response && f.longest_run >= p_.fit.min_length) {
        q = p_.marking.unseen_support;
      }
      if (unseen_travel <= std::max(p_.marking.max_hidden_travel, p_.marking.hold_hidden_travel)) {
        weight *= std::clamp(f.observed_length / (p_.ipm.resolution_z * static_cast<double>(profile.size())), 0.0, 1.0);
      }
    }
    st.confidence = st.confidence <= 0 ? q : (1.0 - weight) * st.confidence + weight * q;
    // Held beyond track.max_coast while its confidence stays reportable: hidden behind a vehicle alongside.
    if (outer && !st.seen_this_frame && st.confidence >= p_.output.min_confidence &&
        unseen_travel <= p_.marking.hold_hidden_travel) {
      st.last_held = now;
    }
  }
}

// An ego side without a fit while the other side is fitted this frame: the lane is measured, so the side lies at
// the tracked width from the seen one. Its confidence weighs what the frame shows of it: paint along the predicted
// line supports it (marking.unseen_support), seen bare road longer than its type's gaps counts against it (as a
// frame without it), anything else (hidden by vehicles, between dashes) leaves the confidence as it is. Held for
// marking.hold_ego_travel metres travelled since its last fit while the confidence stays reportable. Returns
// whether it set the slot's confidence.
bool LaneTrackerImpl::hold_ego_side(int slot, const MarkingProfileFeatures& f, double now) {
  SlotState& st = slots_[slot];
  const int other = slot == kLeft ? kRight : kLeft;
  if (!(p_.marking.hold_ego_travel > 0.0) || st.seen_this_frame || !slots_[other].seen_this_frame) return false;
  if ((now - st.last_seen) * std::abs(speed_) > p_.marking.hold_ego_travel || st.confidence < p_.output.min_confidence) {
    return false;
  }
  constexpr double kMinPaintRun = 1.0;  // [m] a piece of a dash or a line, not a vehicle's edge crossing it
  double allowed_bare = 0.0;            // [m] bare road the boundary's type shows between its paint
  switch (st.marking.current()) {
    case MarkingType::kSolid: allowed_bare = p_.marking.min_gap_length; break;
    case MarkingType::kDashed: allowed_bare = p_.marking.max_dash_gap; break;
    case MarkingType::kBottsDots: allowed_bare = p_.marking.max_dot_gap; break;
    case MarkingType::kNotDetected: break;
  }
  const double weight = kFrameConfidenceWeight;
  if (f.observed_length > 0 && f.peak_response >= p_.filter.min_ridge_response && f.longest_run >= kMinPaintRun) {
    st.confidence = (1.0 - weight) * st.confidence + weight * p_.marking.unseen_support;
  } else if (f.longest_bare > allowed_bare) {
    st.confidence = (1.0 - weight) * st.confidence;
  }
  if (st.confidence >= p_.output.min_confidence) st.last_held = now;
  return true;
}

void LaneTrackerImpl::refine_vanishing_point() {
  if (given_ && !p_.calibration.refine_with_calibration) return;
  if (!slots_[kLeft].seen_this_frame || !slots_[kRight].seen_this_frame) return;
  // The two ego boundaries as straight lines over the near range, in the image; their intersection.
  const double za = p_.ipm.z_min + 2.0, zb = std::min(p_.ipm.z_max, za + 15.0);
  Eigen::Vector3d lines[2];
  for (int s = 0; s < 2; ++s) {
    const int slot = s == 0 ? kLeft : kRight;
    auto a = camera_->project(slot_x(slot, za), za, 0.0), b = camera_->project(slot_x(slot, zb), zb, 0.0);
    if (!a || !b) return;
    lines[s] = a->homogeneous().cross(b->homogeneous());
  }
  const Eigen::Vector3d x = lines[0].cross(lines[1]);
  if (std::abs(x.z()) < 1e-9) return;
  const Eigen::Vector2d vp = x.hnormalized();
  const auto& in = camera_->intrinsics();
  if (!(vp.allFinite()) || vp.x() < 0 || vp.x() > in.width_px || vp.y() < 0 || vp.y() > in.height_px) return;
  add_vanishing_point(vp);
}

// The consensus of the last estimates: the one with the most others within kVpConsensus (ties: the older),
// averaged with those. Single frames with a wrong vanishing point (a truck's edges, a curve) do not move
// the camera, and unlike a coordinate-wise median it needs no majority of good frames in u and v separately.
void LaneTrackerImpl::add_vanishing_point(const Eigen::Vector2d& vp) {
  vp_history_.push_back(vp);
  const std::size_t keep = static_cast<std::size_t>(std::max(1.0, 2.0 / p_.calibration.horizon_smoothing)) | 1u;
  while (vp_history_.size() > keep) vp_history_.pop_front();
  const double radius = kVpConsensus * camera_->intrinsics().width_px;  // [px]
  vp_ = consensus(vp_history_, radius, Eigen::Vector2d(0, 0),
                  [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm(); })
            .mean;
}

// The width prior of Eq. 5.5's road model: the consensus (largest group within kWidthConsensus, averaged) of
// the widths recently measured with both ego sides. Without a calibration the metric scale rests on the
// assumed camera height, so a road's true width reads wider or narrower; the prior follows what is measured.
void LaneTrackerImpl::add_lane_width() {
  const double w = slots_[kRight].fit.a - slots_[kLeft].fit.a;  // [m] at z = 0
  if (!std::isfinite(w) || w < p_.track.min_lane_width || w > p_.track.max_lane_width) return;
  width_history_.push_back(w);
  while (width_history_.size() > kWidthHistory) width_history_.pop_front();
}

std::optional<double> LaneTrackerImpl::measured_lane_width() const {
  if (width_history_.empty()) return std::nullopt;
  const Consensus<double> c =
      consensus(width_history_, kWidthConsensus, 0.0, [](double a, double b) { return std::abs(a - b); });
  if (c.count < kMinWidthVotes) return std::nullopt;
  return c.mean;
}

void LaneTrackerImpl::output(LaneFrameOutput& out) const {
  if (!kf_.initialised()) return;
  const auto& in = camera_->intrinsics();
  // Polyline from the ground under the image bottom row up to polyline_z_max.
  double z_start = p_.ipm.z_min;
  if (auto g = camera_->ground_point(in.cx_px, in.height_px - 1.0)) z_start = std::max(camera_z_ + 0.5, g->y() - 2.0);
  const double C = kf_.state()(kCurvature);
  for (int s = 0; s < kSlots; ++s) {
    const SlotState& st = slots_[s];
    const bool ego = s == kLeft || s == kRight;
    const bool tracked = ego ? true : outer_[s == kLeftLeft ? 0 : 1].active;
    double confidence = st.confidence;
    if (ego && !st.seen_this_frame) {
      // The lane-width prior of Eq. 5.5: a side hidden (by vehicles, wear) while the other is seen lies
      // at the tracked width; reported with a lower confidence than the side it is inferred from, and
      // only when the seen side is clear of the vehicle (else the ego lane itself is in doubt).
      const int other_slot = s == kLeft ? kRight : kLeft;
      const SlotState& other = slots_[other_slot];
      if (other.seen_this_frame && std::abs(slot_x(other_slot, camera_z_) - camera_x_) >= kInferMinDistance) {
        confidence = std::max(confidence, p_.output.inferred_confidence * other.confidence);
      }
    }
    if (!tracked || confidence < p_.output.min_confidence) continue;
    LaneEstimate e;
    const BoundaryFit f = slot_fit_model(s);
    e.boundary.position = kSlotPosition[s];
    e.boundary.lateral_offset = f.a;
    e.boundary.heading = std::atan(f.b);
    e.boundary.curvature = 2.0 * C;  // Eq. 5.5's C Z^2 = C0 Z^2 / 2 of Eq. 7.1
    e.boundary.curvature_rate = 0.0;
    e.boundary.marking = st.marking.current();
    e.boundary.confidence = std::clamp(confidence, 0.0, 1.0);
    // Steps shrink near the camera, where a metre spans many rows; the first point inside the image
    // is joined to the image border along the segment from the previous one.
    std::optional<Eigen::Vector2d> prev;
    const double w = in.width_px - 1.0, h = in.height_px - 1.0;
    auto inside = [&](const Eigen::Vector2d& q) { return q.x() >= 0 && q.x() <= w && q.y() >= 0 && q.y() <= h; };
    for (double z = z_start; z <= p_.output.polyline_z_max + 1e-9;
         z += std::clamp(0.05 * z, 0.1, p_.output.polyline_step)) {
      auto uv = camera_->project(lane_boundary_x(e.boundary, z), z, 0.0);
      if (!uv) continue;
      if (inside(*uv)) {
        if (e.image_polyline.empty() && prev && !inside(*prev)) {
          // Bisect the segment prev -> uv to the border.
          Eigen::Vector2d a = *prev, b = *uv;
          for (int it = 0; it < 30; ++it) {
            const Eigen::Vector2d m = 0.5 * (a + b);
            (inside(m) ? b : a) = m;
          }
          e.image_polyline.push_back(b);
        }
        e.image_polyline.push_back(*uv);
      } else if (!e.image_polyline.empty()) {
        break;  // left the image again (far end or the side)
      }
      prev = uv;
    }
    std::sort(e.image_polyline.begin(), e.image_polyline.end(),
              [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.y() < b.y(); });
    if (e.image_polyline.size() < 2) continue;
    out.lanes.push_back(std::move(e));
  }
  out.valid = !out.lanes.empty();
}

Result<LaneFrameOutput> LaneTrackerImpl::process(const cv::Mat& bgr, TimestampNs t, std::optional<double> ego_speed,
                                                 std::optional<double> yaw_rate,
                                                 const std::vector<VehicleBox>& vehicle_boxes) {
  if (bgr.empty()) return invalid_argument("lane: empty image");
  if (bgr.depth() != CV_8U || (bgr.channels() != 3 && bgr.channels() != 1)) {
    return invalid_argument("lane: the image must be 8-bit BGR or grey");
  }
  if (has_time_ && t < last_t_) {
    return out_of_range("lane: timestamp " + std::to_string(t) + " ns is before the previous frame's " +
                        std::to_string(last_t_) + " ns");
  }
  if (ego_speed && (!std::isfinite(*ego_speed) || std::abs(*ego_speed) > kMaxSpeed)) {
    return invalid_argument("lane: ego speed must be finite and within +-100 m/s");
  }
  if (yaw_rate && (!std::isfinite(*yaw_rate) || std::abs(*yaw_rate) > kMaxYawRate)) {
    return invalid_argument("lane: yaw rate must be finite and within +-3 rad/s");
  }
  auto mask = VehicleMask::create(vehicle_boxes, p_.vehicle_mask);
  if (!mask.ok()) return mask.status();
  LaneFrameOutput out;
  auto stamp = Clock::now();
  auto lap = [&](const char* stage) {
    const auto now = Clock::now();
    out.timings.push_back({stage, std::chrono::duration<double>(now - stamp).count()});
    stamp = now;
  };

  SURROUND_RETURN_IF_ERROR(update_camera(bgr));
  lap("camera");

  mapper_->warp(bgr, ipm_bgr_);
  if (ipm_bgr_.channels() == 3) cv::cvtColor(ipm_bgr_, ipm_grey_, cv::COLOR_BGR2GRAY);
  else ipm_grey_ = ipm_bgr_;
  lap("ipm");

  bank_.apply(ipm_grey_, resp_);
  SteerableFilterBank::ridge_strength(resp_, ridge_);
  lap("filter");

  find_candidates();
  out.candidates = static_cast<int>(cands_.size());
  lap("candidates");

  out.candidates_on_vehicles = remove_vehicle_candidates(*mask, vehicle_boxes, out);
  lap("vehicle_mask");

  const double now = ns_to_seconds(t);
  dt_ = has_time_ ? ns_to_seconds(t - last_t_) : 0.0;
  if (dt_ > kMaxDt) reset_tracks();
  has_time_ = true;
  last_t_ = t;
  speed_ = ego_speed.value_or(p_.track.default_speed);
  yaw_rate_ = yaw_rate.value_or(0.0);
  // Odometry for the marking evidence: only from a measured speed (track.default_speed is an assumption).
  evidence_.advance(p_.marking.accumulate && ego_speed && dt_ > 0 ? std::optional<double>(*ego_speed * dt_)
                                                                  : std::nullopt);
  for (auto& s : slots_) s.seen_this_frame = false;
  ego_inferred_ = false;
  if (kf_.initialised()) {
    kf_.predict(dt_, speed_, yaw_rate_);
    track_ego(now);
  } else {
    initialise_ego(now, vehicle_boxes);
  }
  if (slots_[kLeft].seen_this_frame && slots_[kRight].seen_this_frame && !ego_inferred_) add_lane_width();
  lap("fit");

  if (kf_.initialised()) {
    track_outer(now);
    check_lane_change(out);
    // Both ego sides unseen for too long: the lane is lost.
    if (!alive(kLeft, now) && !alive(kRight, now)) {
      reset_tracks();
      has_time_ = true;
      last_t_ = t;
    }
  }
  lap("track");

  if (kf_.initialised()) classify_markings(*mask, now);
  for (int s = 0; s < kSlots; ++s) {
    if (!alive(s, now)) slots_[s].confidence = 0;
  }
  lap("marking");

  tracked_frames_ = kf_.initialised() ? tracked_frames_ + 1 : 0;
  // A fresh detection may be a car's edge; only a track confirmed over frames moves the camera.
  if (kf_.initialised() && tracked_frames_ > kConfirmFrames) refine_vanishing_point();
  output(out);
  out.calibrated = given_.has_value();
  out.vanishing_point_px = vp_used_;
  ++frame_;
  lap("output");
  return out;
}

Status validate(const LaneParams& p) {
  if (!(p.ipm.x_max > p.ipm.x_min) || !(p.ipm.z_max > p.ipm.z_min)) {
    return invalid_argument("lane.ipm: need x_max > x_min and z_max > z_min");
  }
  if (!(p.track.max_lane_width > p.track.min_lane_width)) {
    return invalid_argument("lane.track: max_lane_width must exceed min_lane_width");
  }
  if (!(p.track.min_tracked_lane_width > 0) || p.track.min_tracked_lane_width > p.track.min_lane_width) {
    return invalid_argument("lane.track.min_tracked_lane_width: must lie in (0, track.min_lane_width]");
  }
  SURROUND_RETURN_IF_ERROR(check_accumulate_params(p.marking, p.ipm.z_min));
  auto mask = VehicleMask::create({}, p.vehicle_mask);  // checks lane.vehicle_mask's ranges
  if (!mask.ok()) return mask.status();
  return Status::ok_status();
}

}  // namespace

Result<std::unique_ptr<LaneTracker>> LaneTracker::create(const LaneParams& params,
                                                         std::optional<camera::PinholeCamera> camera) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  if (camera) {
    auto checked = camera::PinholeCamera::create(camera->intrinsics(), camera->extrinsics());
    if (!checked.ok()) return checked.status().with_context("lane: calibration: ");
    auto ipm = IpmMapper::create(*camera, params.ipm);
    if (!ipm.ok()) return ipm.status();
  }
  return std::unique_ptr<LaneTracker>(new LaneTrackerImpl(params, std::move(camera)));
}

}  // namespace surround::lane
