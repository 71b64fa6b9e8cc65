#pragma once
// A frame's pose from an imported rig: the pose at the time, and when the
// preset's motion bend is on the pose kMotionSampleSeconds before it, so
// the bend follows from the time alone (no simulation state).

#include <fur/mesh/rig.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>

namespace fur {

// Sets frame.pose (the rest pose for clip -1) and frame.pastPose (empty
// unless preset.motion is on and a clip plays).
void poseFrame(FrameParams& frame, const Rig& rig, int clip, double time, const Preset& preset,
               Rig::Playback playback = Rig::Playback::Loop);

} // namespace fur
