// libFuzzer target: scenes::ReplayReader over arbitrary bytes, every frame to the end, each applied
// to a ReplayState (which must accept whatever the reader accepted). Faults in the input are
// expected: an InputError naming the byte offset ("replay: byte 1234: truncated frame"); anything
// else is a bug (fuzz_support.hpp).
#include <sstream>

#include "fuzz_support.hpp"
#include "rubicon/scenes/replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size), std::ios::binary);
    try {
        rubicon::scenes::ReplayReader reader(in, "fuzz.rbr");
        rubicon::scenes::ReplayState state(reader.header());
        while (std::optional<rubicon::scenes::ReplayFrame> frame = reader.next()) {
            state.apply(*frame);
            for (const rubicon::scenes::BodyPose& pose : frame->poses) (void)state.pose(pose.body);
            for (const rubicon::scenes::RopePose& rope : frame->ropes) (void)state.rope(rope.body);
            for (const rubicon::scenes::ReplayEvent& event : frame->events) (void)state.visible(event.body);
        }
    } catch (const rubicon::InputError& e) {
        rubicon::fuzz::checkLocated(e.diagnostics());
        const std::string& message = e.diagnostics().all().front().message;
        if (message.rfind("byte ", 0) != 0) rubicon::fuzz::bug("a replay fault that names no byte: " + message);
    }
    return 0;
}
