#pragma once
// Forward declarations of the PCL cloud type doorsim passes around, so headers that only hold or
// pass a cloud do not pull in PCL's heavy headers (include <pcl/point_cloud.h> and
// <pcl/point_types.h> where points are touched).
namespace pcl {
struct PointXYZRGBA;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace doorsim {
/// An organized (or not) cloud of XYZ + colour points; NaN x/y/z for no return.
using CloudXYZRGBA = pcl::PointCloud<pcl::PointXYZRGBA>;
}  // namespace doorsim
