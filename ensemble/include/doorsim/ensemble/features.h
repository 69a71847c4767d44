#pragma once
// Image features of candidate (shadow) images, as in the thesis (6.2.1, 8.1.2):
//   HOG  — 128 px window, 16 px blocks, 8 px block stride and cells, 9 bins: 8100 values.
//   COV  — region covariance descriptors (Tuzel, Porikli, Meer 2008) on a 99 px window: per pixel
//          (x, y, |Ix|, |Iy|, |∇I|, |Ixx|, |Iyy|, atan(|Ix|/|Iy|)), one 8×8 covariance per
//          sub-window (sizes 33, 66, 99 px in each direction at a 33 px stride: 36 sub-windows),
//          each mapped to a vector space by the matrix logarithm (the tangent space of the SPD
//          manifold at the identity): 36 values each, 1296 in all.
//   PIX  — the pixels of a 100×100 Canny edge image: 10,000 values.
//   HOGH — HOG of the candidate's height image (thesis 5.2.7's "depth handle image": each point's
//          height above the door plane, 0 … the candidate's top), which the thesis found 30%
//          better than binary images for solid handles but could not make for specular ones
//          (here a hole's height image is its door and its glint): 8100 values as HOG. (In a
//          96 px window, 4356 values, it found fewer handles on dev: docs/ENSEMBLE.md, session 30.)
//   COVH — COV of the height image.
// Input: a CV_8UC1 shadow image of any size (resized as each feature needs), or a CV_8UC2 image
// whose channels are the shadow and the height image (candidate_channels); the height features
// need the second. Output: 1×N CV_32F.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace doorsim::ensemble {

enum class FeatureKind { kHog, kCovariance, kCannyPixels, kHeightHog, kHeightCovariance };

std::string to_string(FeatureKind kind);  ///< "HOG", "COV", "PIX", "HOGH", "COVH"
/// Whether the feature is of the height image (a CV_8UC2 input's second channel).
bool uses_height(FeatureKind kind);
/// A candidate's two images as one CV_8UC2 input: channel 0 the shadow, 1 the height image (both
/// CV_8UC1, the same size; else std::invalid_argument).
cv::Mat candidate_channels(const cv::Mat& shadow, const cv::Mat& height);
std::optional<FeatureKind> feature_from_string(const std::string& name);
int feature_length(FeatureKind kind);

cv::Mat extract_features(const cv::Mat& image, FeatureKind kind);
/// One row of features per image (N×D CV_32F), extracted in parallel.
cv::Mat feature_matrix(const std::vector<cv::Mat>& images, FeatureKind kind);

cv::Mat hog_features(const cv::Mat& image);
cv::Mat covariance_features(const cv::Mat& image);
cv::Mat canny_pixel_features(const cv::Mat& image);

/// The 36 COV sub-windows in the 99×99 window.
std::vector<cv::Rect> covariance_subwindows();
/// Matrix logarithm and exponential of a symmetric matrix (eigen-decomposition); the log needs
/// a positive definite one.
cv::Mat spd_log(const cv::Mat& C);
cv::Mat sym_exp(const cv::Mat& L);
/// Upper triangle of a symmetric d×d matrix as d(d+1)/2 values, off-diagonals scaled by √2 (so
/// the Euclidean norm of the vector is the Frobenius norm of the matrix), and back.
cv::Mat vec_sym(const cv::Mat& S);
cv::Mat unvec_sym(const cv::Mat& v, int d);

}  // namespace doorsim::ensemble
