package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.BodySnapshot;
import crappy.world.BodyStates;
import crappy.world.WorldSnapshot;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.InputFrame;
import spacetow.trace.proto.Circle;
import spacetow.trace.proto.Edge;
import spacetow.trace.proto.Line;
import spacetow.trace.proto.Polygon;
import spacetow.trace.proto.Scene;
import spacetow.trace.proto.SceneBody;

/**
 * The hand-encoded {@code /scene} message ({@link SceneProto}) is byte for byte what the generated
 * builders write of the snapshot after update 1, for the three levels (polygons, lines, the ship
 * and payload, named static bodies), a level crashed (its scene also after the crash, with debris)
 * and every fixture scene (circles, edges, lines, boxes, named and unnamed bodies), between them
 * every shape and body type; and it is the same whether the read-out was filled from the world or
 * copied from a snapshot (the branch and live recordings' path).
 */
class HandEncodedSceneTest {

    static Stream<Arguments> runs() {
        return Stream.of(level(1, "complete", 1), level(2, "complete", 1), level(3, "complete", 1),
                level(1, "crash", 700),
                scene("joints.json"), scene("pendulum.json"), scene("sleeping-stack.json"), scene("tune-drop.json"),
                scene("tune-spring.json"), scene("tune-stack.json"),
                Arguments.of("rain of 40", Runs.scene("rain-40.json", RecordBench.rain(40), Map.of()), List.of(), 1));
    }

    private static Arguments level(int number, String kind, int at) {
        Path script = TraceFiles.script(number, kind);
        List<InputFrame> frames = TraceFiles.script(script).frames();
        return Arguments.of("level " + number + " " + kind + " after update " + at, Runs.level(number,
                script.getFileName().toString(), TraceFiles.read(script), Map.of(), Runs.DEFAULT_SEED), frames, at);
    }

    private static Arguments scene(String file) {
        return Arguments.of(file, TraceFiles.scene(file), List.of(), 1);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("runs")
    void sceneIsWhatTheBuildersWrite(String name, RunInfo run, List<InputFrame> frames, int at) {
        Simulation simulation = Simulations.build(run);
        for (int k = 1; k <= at; k++) {
            simulation.step(k <= frames.size() ? frames.get(k - 1) : InputFrame.NONE);
        }
        WorldSnapshot snapshot = simulation.snapshot();
        byte[] expected = builders(run, snapshot, simulation);

        BodyStates read = new BodyStates();
        simulation.readBodies(read);
        ProtoBuffer buffer = new ProtoBuffer();
        SceneProto.encode(run, read, new RoleBytes(), simulation, buffer);
        assertArrayEquals(expected, Arrays.copyOf(buffer.array(), buffer.size()), name + ": read from the world");

        BodyStates copied = new BodyStates();
        copied.copy(snapshot);
        SceneProto.encode(run, copied, new RoleBytes(), simulation, buffer);
        assertArrayEquals(expected, Arrays.copyOf(buffer.array(), buffer.size()), name + ": copied from a snapshot");
    }

    /** Between them the runs reach every shape and every body type. */
    @Test
    void theRunsReachEveryShapeAndBodyType() {
        Set<String> seen = new HashSet<>();
        runs().forEach(arguments -> {
            Object[] a = arguments.get();
            Simulation simulation = Simulations.build((RunInfo) a[1]);
            simulation.step(InputFrame.NONE);
            for (BodySnapshot b : simulation.snapshot().bodies()) {
                seen.add(b.shape().getClass().getSimpleName());
                seen.add(b.type().name());
            }
        });
        assertTrue(seen.containsAll(List.of("CircleShape", "EdgeShape", "LineShape", "PolygonShape", "STATIC", "DYNAMIC",
                "KINEMATIC")), "seen: " + seen);
    }

    /** The bytes the recorder wrote before the scene was encoded by hand. */
    private static byte[] builders(RunInfo run, WorldSnapshot first, Simulation simulation) {
        Scene.Builder scene = Scene.newBuilder().setKind(run.kind()).setId(run.sourceId())
                .setSourceFile(run.sourceFile()).setSourceSha256(run.sourceSha256());
        for (BodySnapshot b : first.bodies()) {
            SceneBody.Builder body = SceneBody.newBuilder().setId(b.id()).setRole(simulation.role(b.id(), b.tags()))
                    .setTypeValue(ProtobufTraceWriter.typeNumber(b.type())).setX(b.x()).setY(b.y())
                    .setAngle(b.angle());
            shape(body, b.shape());
            scene.addBodies(body);
        }
        return scene.build().toByteArray();
    }

    private static void shape(SceneBody.Builder body, Shape shape) {
        if (shape instanceof CircleShape c) {
            body.setCircle(Circle.newBuilder().setCenter(EventProto.point(c.center())).setRadius(c.radius()));
        } else if (shape instanceof EdgeShape e) {
            body.setEdge(Edge.newBuilder().setStart(EventProto.point(e.start())).setEnd(EventProto.point(e.end()))
                    .setDepth(e.depth()));
        } else if (shape instanceof LineShape l) {
            body.setLine(Line.newBuilder().setStart(EventProto.point(l.start())).setEnd(EventProto.point(l.end())));
        } else if (shape instanceof PolygonShape p) {
            Polygon.Builder polygon = Polygon.newBuilder();
            for (Vec2 v : p.vertices()) {
                polygon.addVertices(EventProto.point(v));
            }
            body.setPolygon(polygon);
        }
    }
}
