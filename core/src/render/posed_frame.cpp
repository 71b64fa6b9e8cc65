#include <fur/render/posed_frame.hpp>

namespace fur {

void poseFrame(FrameParams& frame, const Rig& rig, int clip, double time, const Preset& preset,
               Rig::Playback playback)
{
    frame.pose = rig.pose(clip, time, playback);
    frame.pastPose = {};
    // Looped, the moment before the start is the end of the clip; held, the
    // clip's first moment has no motion before it.
    if (preset.motion.on() && clip >= 0 && !frame.pose.empty())
        frame.pastPose = rig.pose(clip, time - kMotionSampleSeconds, playback);
}

} // namespace fur
