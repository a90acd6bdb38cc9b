package reference;

import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.MassProperties;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import spacetow.bench.QualityProbe;

/**
 * The Java side of the Box2D v3 comparison (box2d/driver.c runs the engine):
 * <ul>
 * <li>{@code Box2dScene export <scene> <scene.txt>} writes the scene's bodies, converted from the
 * world CRAPPY's scene class builds, in the driver's input format (its header states it);</li>
 * <li>{@code Box2dScene probe <scene> <on|off> <poses.bin> <us_per_update> <asleep_at>} replays the
 * poses the driver wrote for its untimed run into the CRAPPY world, step by step, through the scene's
 * own {@link QualityProbe}, and prints the check line and
 * {@code engine=box2d scene=<s> rest=<on|off> us_per_update=<m> quality=<v> asleep_at=<u>}.</li>
 * </ul>
 *
 * <p>Mapping: type, origin, angle, friction and restitution copied (Box2D combines materials as
 * CRAPPY does: friction √(μA·μB), restitution max, bouncing only above 1 m/s of approach); the
 * velocity becomes the origin's (Box2D's body definition takes the origin's, CRAPPY's the centre of
 * mass's); dynamic bodies get CRAPPY's mass, centroid and inertia. A circle is a circle and a
 * polygon a polygon of radius 0 (Box2D has no polygon skin to compensate, unlike JBox2D). A one-way
 * edge becomes a one-sided chain segment, which collides on the right of its direction while
 * CRAPPY's face looks left, so it runs from the edge's end to its start; its ghost vertices are the
 * far ends of the joined edges ({@link EdgeNeighbours}), or the segment extended straight where
 * nothing joins. Box2D's segments have no depth behind them.
 */
public final class Box2dScene {
    private Box2dScene() {
    }

    public static void main(String[] args) throws IOException {
        if (args.length == 3 && args[0].equals("export")) {
            export(SceneWorld.of(args[1]), Path.of(args[2]));
        } else if (args.length == 6 && args[0].equals("probe")) {
            probe(SceneWorld.of(args[1]), args[2], Path.of(args[3]), args[4], args[5]);
        } else {
            throw new IllegalArgumentException("arguments must be export <scene> <scene.txt> or probe <scene> <on|off>"
                    + " <poses.bin> <us_per_update> <asleep_at> but were " + String.join(" ", args));
        }
    }

    private static void export(SceneWorld scene, Path file) throws IOException {
        List<BodyDef> defs = scene.defs();
        EdgeNeighbours neighbours = new EdgeNeighbours(defs);
        try (PrintWriter out = new PrintWriter(Files.newBufferedWriter(file))) {
            out.println("scene " + scene.scene().name() + " " + scene.scene().updates() + " " + defs.size());
            for (int i = 0; i < defs.size(); i++) {
                out.println(body(defs.get(i)) + " " + shape(defs.get(i), neighbours, i));
            }
        }
    }

    private static String body(BodyDef def) {
        String type = switch (def.type()) {
            case STATIC -> "static";
            case DYNAMIC -> "dynamic";
            case KINEMATIC -> throw new IllegalArgumentException("body type must be static or dynamic but was kinematic");
        };
        MassProperties mp = def.shape().massProperties(def.density());
        // The origin's velocity: the centre of mass's minus ω × (centroid − origin), in world axes.
        double c = DMath.cos(def.angle());
        double s = DMath.sin(def.angle());
        double rx = c * mp.centroid().x() - s * mp.centroid().y();
        double ry = s * mp.centroid().x() + c * mp.centroid().y();
        double w = def.angularVelocity();
        return join("body", type, def.position().x(), def.position().y(), def.angle(), def.velocity().x() + w * ry,
                def.velocity().y() - w * rx, w, def.friction(), def.restitution(), mp.mass(), mp.centroid().x(),
                mp.centroid().y(), mp.inertiaAboutCentroid());
    }

    private static String shape(BodyDef def, EdgeNeighbours neighbours, int i) {
        if (def.shape() instanceof CircleShape circle) {
            return join("circle", circle.center().x(), circle.center().y(), circle.radius());
        }
        if (def.shape() instanceof PolygonShape polygon) {
            StringBuilder line = new StringBuilder("polygon " + polygon.vertexCount());
            for (int k = 0; k < polygon.vertexCount(); k++) {
                line.append(' ').append(polygon.vertexX(k)).append(' ').append(polygon.vertexY(k));
            }
            return line.toString();
        }
        if (def.shape() instanceof EdgeShape edge) {
            Vec2 ghostBeforeEnd = neighbours.after(i) != null ? neighbours.after(i) : edge.end().times(2).minus(edge.start());
            Vec2 ghostAfterStart = neighbours.before(i) != null ? neighbours.before(i)
                    : edge.start().times(2).minus(edge.end());
            return join("segment", edge.end().x(), edge.end().y(), edge.start().x(), edge.start().y(),
                    ghostBeforeEnd.x(), ghostBeforeEnd.y(), ghostAfterStart.x(), ghostAfterStart.y());
        }
        throw new IllegalArgumentException("body " + i + " shape must be a circle, polygon or edge but was "
                + def.shape().kind());
    }

    private static String join(Object... fields) {
        StringBuilder line = new StringBuilder();
        for (Object field : fields) {
            line.append(line.length() == 0 ? "" : " ").append(field);
        }
        return line.toString();
    }

    private static void probe(SceneWorld scene, String rest, Path poses, String micros, String asleepAt)
            throws IOException {
        Box2dPoses box2d = new Box2dPoses(poses);
        System.out.println(scene.check("box2d", box2d));
        QualityProbe probe = scene.scene().probe(scene.mirror());
        for (int u = 0; u < box2d.updates(); u++) {
            box2d.step();
            scene.mirror(box2d);
            probe.observe();
        }
        System.out.println(String.format(Locale.ROOT, "engine=box2d scene=%s rest=%s us_per_update=%s quality=%.6f"
                + " asleep_at=%s", scene.scene().name(), rest, micros, probe.value(), asleepAt));
    }
}
