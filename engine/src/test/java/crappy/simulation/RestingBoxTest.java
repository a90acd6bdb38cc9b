package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.geometry.PolygonShape;
import crappy.math.Transform;
import crappy.math.Vec2;
import crappy.world.World;
import org.junit.jupiter.api.Test;

/**
 * A unit box dropped onto a floor edge settles on its face, not on its centroid (as it
 * would if polygons were collided as circles), and then stays put for 100 000 updates (2000 simulated seconds, ten million
 * contact iterations; about 14 s of CPU). The same run with its figures and timing is also a
 * command: {@code java -cp engine/target/classes:engine/target/test-classes
 * crappy.simulation.RestingBoxTest 100000} (figures in docs/collision.md).
 */
public class RestingBoxTest {
    static final double SIZE = 1.0;

    /** Worst penetration, speed and bottom-corner height difference over {@code updates} updates after settling. */
    record Figures(double penetration, double speed, double tilt) {
    }

    static Figures run(int updates) {
        World world = new World();
        ContactScenes.floor(world, 5, 0.5, 0.0);
        Body box = ContactScenes.dynamic(world, PolygonShape.box(SIZE / 2, SIZE / 2), 0.3, 0.6, 0.5, 0.0);
        for (int u = 0; u < 100; u++) {
            world.update(); // 2 s to fall 0.1 and settle
        }
        double pen = 0;
        double speed = 0;
        double tilt = 0;
        for (int u = 0; u < updates; u++) {
            world.update();
            Transform t = box.transform();
            Vec2 left = t.apply(new Vec2(-SIZE / 2, -SIZE / 2));
            Vec2 right = t.apply(new Vec2(SIZE / 2, -SIZE / 2));
            pen = Math.max(pen, -Math.min(left.y(), right.y()));
            speed = Math.max(speed, box.velocity().length() + Math.abs(box.angularVelocity()) * SIZE);
            tilt = Math.max(tilt, Math.abs(left.y() - right.y()));
        }
        return new Figures(pen, speed, tilt);
    }

    @Test
    void boxRestsOnItsFaceNotItsCentroid() {
        Figures f = run(100_000);
        assertTrue(f.penetration() < 0.005 * SIZE, "penetration " + f.penetration());
        assertTrue(f.speed() < 1e-4, "speed " + f.speed());
        assertTrue(f.tilt() < 1e-6, "bottom corners differ in height by " + f.tilt());
    }

    /** The full-length figure: {@code java -cp ... crappy.simulation.RestingBoxTest [updates]}. */
    public static void main(String[] args) {
        int updates = args.length > 0 ? Integer.parseInt(args[0]) : 100_000;
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        long t0 = cpu.getCurrentThreadCpuTime();
        Figures f = run(updates);
        System.out.printf("%d updates: max penetration %.3e (%.3f%% of size), max speed %.3e, max tilt %.3e, %.1f CPU µs/update%n",
                updates, f.penetration(), 100 * f.penetration() / SIZE, f.speed(), f.tilt(),
                (cpu.getCurrentThreadCpuTime() - t0) / 1e3 / (updates + 100));
    }
}
