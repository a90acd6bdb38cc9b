package spacetow.trace;

import crappy.math.Vec2;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;
import spacetow.level.BodyDef;
import spacetow.level.SceneDef;

/**
 * Test traces that do not match their own source: the pendulum scene recorded with the bob's
 * start y moved by 1 ulp, but labelled as the unchanged scene, so a replay diverges.
 */
public final class DivergentTraces {
    private DivergentTraces() {
    }

    public static void pendulum(Path out, long updates) throws IOException {
        RunInfo run = TraceFiles.pendulum();
        UnaryOperator<SceneDef> nudge = scene -> {
            List<BodyDef> bodies = new ArrayList<>(scene.bodies());
            BodyDef b = bodies.get(1);
            bodies.set(1, new BodyDef(b.name(), b.type(), new Vec2(b.position().x(), Math.nextUp(b.position().y())),
                    b.angle(), b.velocity(), b.angularVelocity(), b.shape(), b.density(), b.friction(), b.restitution(),
                    b.tags(), b.canCollideWith(), b.intangible(), b.frozenPosition(), b.frozenRotation(),
                    b.mass(), b.inertia(), b.script()));
            return new SceneDef(scene.name(), scene.world(), bodies, scene.connectors(), scene.joints());
        };
        try (OutputStream stream = Files.newOutputStream(out)) {
            Recorder.record(Simulations.build(run, nudge, UnaryOperator.identity()), run, List.of(), updates,
                    RecordingOptions.defaults(), stream);
        }
    }
}
