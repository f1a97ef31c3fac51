// The cxx bridge's C++ side: runs the transcription and copies its arrays out.
#pragma once
#include "rust/cxx.h"

namespace legacy {
struct RotKey;
struct Euler3;
struct ClipData;
struct InitOutput;
struct FilterOutput;
struct Point;
struct GridOutput;
struct BankData;
struct SumOutput;

InitOutput run_init(const ClipData& walk, const ClipData& pose, rust::Slice<const float> times,
                    rust::Slice<const float> blended_times);
InitOutput run_init_timewarp(const ClipData& walk, const ClipData& pose, rust::Slice<const float> times,
                             rust::Slice<const float> blended_times);
FilterOutput run_filter(const ClipData& clip);
SumOutput run_sederberg_summed(const BankData& a, const BankData& b);
GridOutput run_sederberg_grid(rust::Slice<const Point> down, rust::Slice<const Point> across);
BankData run_sederberg(const BankData& a, const BankData& b);
Euler3 convert_to_euler(RotKey q);
RotKey convert_to_quaternion(Euler3 e);
}  // namespace legacy
