package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.Channel;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.Message;
import spacetow.mcap.ReadOptions;
import spacetow.trace.proto.State;

/**
 * The joints scene ({@code fixtures/scenes/joints.json}: every kind of joint and a scripted
 * platform) records, replays without divergence from the start and from a keyframe (which carries
 * the joints' impulses), and its {@code /state} messages list every joint.
 */
class JointTraceTest {
    private static final long UPDATES = 300;

    @TempDir
    Path dir;

    private Path record() throws IOException {
        Path out = dir.resolve("joints.mcap");
        Recorder.record(TraceFiles.scene("joints.json"), List.of(), UPDATES,
                RecordingOptions.defaults().withKeyframeEvery(100).withFoxglove(true), out);
        return out;
    }

    @Test
    void jointsSceneReplaysFromTheStartAndFromAKeyframe() throws IOException {
        Trace trace = TraceReader.read(record());
        assertEquals(3, trace.keyframes().size());
        ReplayResult whole = new Replayer(trace).replay();
        assertNull(whole.divergence(), () -> whole.divergence().describe());
        assertEquals(UPDATES, whole.statesCompared());
        ReplayResult resumed = new Replayer(trace).replay(250);
        assertNull(resumed.divergence(), () -> resumed.divergence().describe());
        assertEquals(UPDATES - 250 + 1, resumed.statesCompared());
    }

    @Test
    void everyStateListsTheJointsWithTheirAnchors() throws IOException {
        Path file = record();
        int states = 0;
        try (InputStream in = Files.newInputStream(file)) {
            McapStreamReader reader = new McapStreamReader(in, ReadOptions.defaults());
            int stateChannel = -1;
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                if (r instanceof Channel c && c.topic().equals(TraceFormat.STATE)) {
                    stateChannel = c.id();
                }
                if (r instanceof Message m && m.channelId() == stateChannel) {
                    State state = State.parseFrom(m.data());
                    assertEquals(6, state.getJointsCount(), "update " + state.getUpdate());
                    assertEquals("revolute", state.getJoints(1).getKind());
                    assertEquals(3, state.getJoints(1).getBodyB());
                    // the hinge holds: its two anchors agree to well within a millimetre
                    double gap = Math.hypot(state.getJoints(1).getAnchorBx() - state.getJoints(1).getAnchorAx(),
                            state.getJoints(1).getAnchorBy() - state.getJoints(1).getAnchorAy());
                    assertTrue(gap < 1e-3, "hinge gap " + gap);
                    states++;
                }
            }
        }
        assertEquals(UPDATES, states);
    }
}
