package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.WorldState;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;
import spacetow.trace.proto.Keyframe;

/**
 * The hand-encoded {@code /keyframes} message ({@link KeyframeProto}) is byte for byte what the
 * generated builders write for the same state ({@link KeyframeWorldProto#of},
 * {@link KeyframeSessionProto#of}), at every 25th update of runs that between them reach every
 * kind of field: a crash (crash site, debris and their spawn updates, frozen bodies), towing (the
 * rope, a connector), a lost level, the {@code fast} preset (contact settings that are not the
 * default), the soft step (its own settings message), joints (packed impulses), sleeping bodies (sleep settings, still times) and a plain
 * scene (no session).
 */
class HandEncodedKeyframeTest {
    private static final int EVERY = 25;

    static Stream<Arguments> runs() {
        return Stream.of(
                level(1, "crash", Map.of()),
                level(2, "complete", Map.of()),
                level(3, "lose", Map.of()),
                level(1, "complete", Map.of("velocityPasses", "2", "positionPasses", "2",
                        "impulseTiming", "THIS_ITERATION", "integrator", "RK4")),
                level(2, "complete", Map.of("softStep", "true", "contactHertz", "25", "relax", "false")),
                Arguments.of("joints scene", TraceFiles.scene("joints.json"), List.of(), 400),
                Arguments.of("sleeping stack", TraceFiles.scene("sleeping-stack.json"), List.of(), 300),
                Arguments.of("pendulum", TraceFiles.pendulum(), List.of(), 200));
    }

    private static Arguments level(int number, String kind, Map<String, String> overrides) {
        Path script = TraceFiles.script(number, kind);
        List<InputFrame> frames = TraceFiles.script(script).frames();
        return Arguments.of("level " + number + " " + kind + (overrides.isEmpty() ? "" : " " + overrides),
                Runs.level(number, script.getFileName().toString(), TraceFiles.read(script), overrides,
                        Runs.DEFAULT_SEED), frames, frames.size());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("runs")
    void everyKeyframeIsWhatTheBuildersWrite(String name, RunInfo run, List<InputFrame> frames, int updates) {
        Simulation simulation = Simulations.build(run);
        ProtoBuffer buffer = new ProtoBuffer();
        int compared = 0;
        for (int k = 1; k <= updates; k++) {
            simulation.step(k <= frames.size() ? frames.get(k - 1) : InputFrame.NONE);
            if (k % EVERY != 0 && k != 1) {
                continue;
            }
            WorldState world = simulation.captureWorld();
            Optional<SessionState> session = simulation.captureSession();
            KeyframeProto.encode(k, world, session, buffer);
            assertArrayEquals(builders(k, world, session), Arrays.copyOf(buffer.array(), buffer.size()),
                    name + ": the keyframe after update " + k + " differs from the builders' bytes");
            compared++;
        }
        assertTrue(compared >= updates / EVERY, name + ": " + compared + " keyframes compared");
    }

    /** The bytes the recorder wrote before the keyframe was encoded by hand. */
    private static byte[] builders(long update, WorldState state, Optional<SessionState> session) {
        Keyframe.Builder keyframe = Keyframe.newBuilder().setUpdate(update).setHash(state.stateHash())
                .setWorld(KeyframeWorldProto.of(state));
        session.ifPresent(s -> keyframe.setSession(KeyframeSessionProto.of(s)));
        return keyframe.build().toByteArray();
    }
}
