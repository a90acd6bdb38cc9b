package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.SleepSettings;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A trace of {@code fixtures/scenes/sleeping-stack.json} (sleeping on): the boxes sleep from update
 * 25, the ball lands on one of them near update 100, waking it, and both sleep again about 25
 * updates later. Keyframes every 40 updates therefore hold bodies asleep (40, 80), bodies awake
 * part way through their still time (120) and all asleep (160, 200): resuming from each must
 * continue bit for bit, which only holds if asleep and stillTime survive the keyframe.
 */
class SleepTraceTest {
    private static final long UPDATES = 200;
    private static final int KEYFRAME_EVERY = 40;

    @TempDir
    static Path dir;

    private static Trace trace;
    private static ReplayResult full;

    @BeforeAll
    static void record() throws IOException {
        Path out = dir.resolve("sleeping-stack.mcap");
        Recorder.record(TraceFiles.scene("sleeping-stack.json"), List.of(), UPDATES,
                RecordingOptions.defaults().withKeyframeEvery(KEYFRAME_EVERY), out);
        trace = TraceReader.read(out);
        full = new Replayer(trace).replay();
    }

    private static JsonNode body(long keyframe, int index) {
        return trace.keyframes().get(keyframe).path("world").path("bodies").get(index);
    }

    @Test
    void theTraceStoresTheScenesSleepSettingsAndReplaysWithoutDivergence() {
        assertEquals(new SleepSettings(true, 0.01, 0.035, 0.5), trace.run().config().sleep());
        assertTrue(trace.runMetadata().get("world_config").contains("\"sleep\":true,"), trace.runMetadata().get("world_config"));
        assertNull(full.divergence(), () -> full.divergence().describe());
        assertEquals(UPDATES, full.statesCompared());
    }

    @Test
    void theKeyframesHoldAsleepAndPartlyStillBodies() {
        // bodies in file order: ground, bottom, middle, top, single, ball
        JsonNode bottomAt80 = body(80, 1);
        assertTrue(bottomAt80.path("asleep").asBoolean(), bottomAt80.toString());
        JsonNode ballAt80 = body(80, 5);
        assertFalse(ballAt80.has("asleep"), "the falling ball has never been still: " + ballAt80);
        JsonNode singleAt120 = body(120, 4);
        assertFalse(singleAt120.path("asleep").asBoolean(true), singleAt120.toString());
        double still = DoubleBits.parse(singleAt120.path("stillTimeBits").asText(), "stillTimeBits");
        assertTrue(still > 0.0 && still < 0.5, "woken by the ball, part way to sleeping again: " + still);
        assertFalse(body(KEYFRAME_EVERY, 0).has("asleep"), "a static body carries no sleep state");
    }

    @Test
    void resumingFromEveryKeyframeContinuesBitForBit() {
        for (long from = KEYFRAME_EVERY; from <= UPDATES; from += KEYFRAME_EVERY / 2) {
            ReplayResult part = new Replayer(trace).replay(from);
            long at = from;
            assertNull(part.divergence(), () -> "from " + at + ": " + part.divergence().describe());
            assertEquals(from / KEYFRAME_EVERY * KEYFRAME_EVERY, part.resumedFrom(), "from " + from);
            for (long k = from; k <= UPDATES; k++) {
                assertEquals(full.hashes()[(int) k], part.hashes()[(int) k], "from " + from + ", update " + k);
                assertEquals(trace.states().get(k).hash(), part.hashes()[(int) k], "recorded hash, update " + k);
            }
        }
    }
}
