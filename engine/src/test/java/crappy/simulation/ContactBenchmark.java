package crappy.simulation;

import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import java.lang.management.ManagementFactory;
import java.util.function.Supplier;

/**
 * Cost of contact scenes at the default configuration: thread CPU µs and bytes allocated per update in
 * steady state. Run:
 * {@code mvn -o -q -pl engine test-compile && java -cp engine/target/classes:engine/target/test-classes crappy.simulation.ContactBenchmark}
 */
public final class ContactBenchmark {
    private ContactBenchmark() {
    }

    public static void main(String[] args) {
        System.out.println("| scene | CPU µs/update | bytes allocated/update |");
        System.out.println("|---|---:|---:|");
        measure("box resting on a floor", () -> {
            World w = new World();
            ContactScenes.floor(w, 5, 0.5, 0);
            ContactScenes.dynamic(w, PolygonShape.box(0.5, 0.5), 0, 0.5, 0.5, 0);
            return w;
        });
        measure("stack of 10 boxes", () -> {
            World w = new World();
            StackTest.stack(w);
            return w;
        });
        measure("100 circles and boxes in a bin", ContactBenchmark::bin);
    }

    private static World bin() {
        World w = new World();
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.5)));
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-5, 20), new Vec2(-5, 0), 0.5)));
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(5, 0), new Vec2(5, 20), 0.5)));
        for (int i = 0; i < 100; i++) {
            double x = -4 + (i % 10) * 0.85;
            double y = 0.5 + (i / 10) * 0.9;
            w.addBody(BodyDef.dynamic(i % 2 == 0 ? CircleShape.of(0.35) : PolygonShape.box(0.35, 0.35))
                    .withPosition(x + 0.05 * (i % 3), y).withMaterial(0.2, 0.5));
        }
        return w;
    }

    private static void measure(String name, Supplier<World> scene) {
        World w = scene.get();
        for (int i = 0; i < 500; i++) {
            w.update(); // settle and warm up the JIT
        }
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long tid = Thread.currentThread().getId();
        int n = 1000;
        long bytes0 = mx.getThreadAllocatedBytes(tid);
        long t0 = mx.getCurrentThreadCpuTime();
        for (int i = 0; i < n; i++) {
            w.update();
        }
        long t1 = mx.getCurrentThreadCpuTime();
        long bytes1 = mx.getThreadAllocatedBytes(tid);
        System.out.printf("| %s | %.1f | %d |%n", name, (t1 - t0) / 1e3 / n, (bytes1 - bytes0) / n);
    }
}
