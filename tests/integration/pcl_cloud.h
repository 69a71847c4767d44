#pragma once
// The full PCL cloud type for tests that look inside Frame::cloud_C.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
