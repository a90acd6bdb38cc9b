package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.InvalidProtocolBufferException;
import crappy.dynamics.ContactPoint;
import crappy.dynamics.ContactPoints;
import crappy.world.BodyStates;
import foxglove.SceneUpdateOuterClass.SceneUpdate;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * The Foxglove scene updates the recorder encodes by hand from the read-out of the world's state
 * ({@code /foxglove/level} once, {@code /foxglove/scene} and the contact arrows of
 * {@code /foxglove/contacts} every update) are byte for byte what the generated builders made of
 * a snapshot ({@link FoxgloveBuilders}), at every update of: level 1 won, level 1 crashed (debris
 * appears, so bodies join the scene), level 3 won, the joints scene (boxes, circles, an edge, a
 * line, three kinds of joint) and the pendulum scene (connectors). Each level has updates both
 * with and without contacts.
 */
class FoxgloveSceneBytesTest {

    static Stream<Arguments> runs() {
        return Stream.of(level(1, "complete"), level(1, "crash"), level(3, "complete"),
                Arguments.of("joints scene", TraceFiles.scene("joints.json"), List.of(), 400),
                Arguments.of("pendulum scene", TraceFiles.pendulum(), List.of(), 400));
    }

    private static Arguments level(int level, String ending) {
        Path file = TraceFiles.script(level, ending);
        InputScript script = TraceFiles.script(file);
        RunInfo run = Runs.level(level, file.getFileName().toString(), TraceFiles.read(file), Map.of(),
                Runs.DEFAULT_SEED);
        return Arguments.of("level " + level + " " + ending, run, script.frames(), script.size());
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("runs")
    void handEncodedSceneUpdatesAreTheBuildersBytes(String name, RunInfo run, List<InputFrame> frames, int updates)
            throws InvalidProtocolBufferException {
        Simulation simulation = Simulations.build(run);
        FoxgloveBuilders builders = new FoxgloveBuilders();
        FoxgloveScene scene = new FoxgloveScene();
        Rotations rotations = new Rotations();
        Rotations normals = new Rotations();
        BodyStates bodies = new BodyStates();
        RoleBytes roles = new RoleBytes();
        ProtoBuffer buffer = new ProtoBuffer();
        StringBuilder text = new StringBuilder();
        ContactPoints readOut = new ContactPoints();
        int withContacts = 0;
        int withoutContacts = 0;
        int maxEntities = 0;
        int deletions = 0;
        for (int k = 1; k <= updates; k++) {
            simulation.step(k <= frames.size() ? frames.get(k - 1) : InputFrame.NONE);
            long time = TraceFormat.logTime(k, run.config().deltaT());
            String where = name + ", update " + k + ": ";
            simulation.readBodies(bodies);
            if (k == 1) {
                FoxgloveProto.level(bodies, buffer);
                assertArrayEquals(FoxgloveBuilders.level(simulation.snapshot().bodies()),
                        Arrays.copyOf(buffer.array(), buffer.size()), where + "/foxglove/level");
            }
            byte[] expected = builders.moving(time, simulation.snapshot(), simulation);
            scene.moving(time, bodies, roles, simulation, rotations, buffer);
            assertArrayEquals(expected, Arrays.copyOf(buffer.array(), buffer.size()), where + "/foxglove/scene");
            SceneUpdate decoded = SceneUpdate.parseFrom(expected);
            maxEntities = Math.max(maxEntities, decoded.getEntitiesCount());
            deletions += decoded.getDeletionsCount();

            List<ContactPoint> points = simulation.contactPoints();
            simulation.readContactPoints(readOut);
            FoxgloveContacts.arrows(time, k, readOut, normals, buffer, text);
            assertArrayEquals(FoxgloveBuilders.arrows(time, k, points), Arrays.copyOf(buffer.array(), buffer.size()),
                    where + "/foxglove/contacts with " + points.size() + " points");
            if (points.isEmpty()) {
                withoutContacts++;
            } else {
                withContacts++;
            }
        }
        // A level's ship flies free before it touches anything; the joints scene rests on its floor throughout.
        assertTrue(withContacts > 0 && (withoutContacts > 0 || !run.kind().equals("game")), name
                + ": updates with contacts (" + withContacts + ") and without (" + withoutContacts + ") compared");
        assertTrue(maxEntities >= 3, name + ": moving bodies drawn (at most " + maxEntities + " entities)");
        assertTrue(!name.contains("crash") || deletions > 0, name + ": bodies that left the scene deleted");
    }
}
