#pragma once

#include <cstdint>

namespace lsnav::common {

// The largest samples lsnav sends (idl/sample_limits.idl holds the same numbers, which
// size the DDS types; a static_assert in the transport keeps them equal). The config
// validator rejects an experiment whose network or sequences would not fit.
inline constexpr uint32_t kMaxSequenceSteps = 160;
inline constexpr uint32_t kMaxObservationSize = 362;  // 360 beams + d_g + beta
inline constexpr uint32_t kMaxObservationFloats = (kMaxSequenceSteps + 1) * kMaxObservationSize;
inline constexpr uint32_t kMaxLstmUnits = 1024;
inline constexpr uint32_t kMaxWeights = 4194304;
inline constexpr uint32_t kMaxActorSessions = 4096;
inline constexpr uint32_t kMaxEpisodeRecordBytes = 2048;

}  // namespace lsnav::common
