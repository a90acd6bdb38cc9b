package crappy.simulation;

import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyType;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SoftStep;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;

/**
 * A contact scene for determinism checks: circles, boxes and triangles with mixed friction and
 * restitution tumbling into a V of edges with a line shelf and a kinematic paddle, at 20
 * iterations per update so it stays quick in an interpreter-only JVM. Prints one "update hash"
 * line per update: the child-JVM side of {@link ContactDeterminismTest}. Arguments: updates, and
 * {@code soft} to run the scene with the soft step ({@link #SOFT}) instead.
 */
public final class ContactHashRunner {
    static final WorldConfig LIGHT = new WorldConfig(WorldConfig.DEFAULT_GRAVITY, 0.02, 20, 2,
            WorldConfig.DEFAULT_INTEGRATOR);

    /** The soft step as Box2D v3 runs: one iteration of 4 sub-steps per 1/60 s update. */
    static final WorldConfig SOFT = new WorldConfig(WorldConfig.DEFAULT_GRAVITY, 1.0 / 60, 1, 4,
            Integrator.SEMI_IMPLICIT_EULER, new ContactSettings(1, 3, ImpulseTiming.NEXT_ITERATION, SoftStep.ON));

    private ContactHashRunner() {
    }

    static World scene() {
        return scene(LIGHT);
    }

    static World scene(WorldConfig config) {
        World w = new World(config);
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-6, 6), new Vec2(0, 0), 0.3)).withMaterial(0.1, 0.4));
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(0, 0), new Vec2(6, 6), 0.3)).withMaterial(0.1, 0.4));
        w.addBody(BodyDef.staticBody(new LineShape(new Vec2(-3, 4), new Vec2(-1, 3.5))).withMaterial(0.3, 0.2));
        w.addBody(BodyDef.of(BodyType.KINEMATIC, PolygonShape.box(1, 0.1)).withPosition(2, 3).withAngularVelocity(1.5));
        for (int i = 0; i < 18; i++) {
            double x = -3 + (i % 6) * 1.1;
            double y = 6 + (i / 6) * 1.2;
            BodyDef def;
            if (i % 3 == 0) {
                def = BodyDef.dynamic(CircleShape.of(0.3 + 0.02 * i));
            } else if (i % 3 == 1) {
                def = BodyDef.dynamic(PolygonShape.box(0.3, 0.2 + 0.01 * i));
            } else {
                def = BodyDef.dynamic(PolygonShape.of(List.of(new Vec2(-0.3, -0.2), new Vec2(0.35, -0.2), new Vec2(0, 0.3))));
            }
            w.addBody(def.withPosition(x, y).withAngle(0.3 * i).withVelocity(0.2 * (i % 4) - 0.3, 0)
                    .withMaterial(0.1 * (i % 5), 0.1 + 0.15 * (i % 4)));
        }
        return w;
    }

    static long[] hashes(int updates) {
        return hashes(updates, LIGHT);
    }

    static long[] hashes(int updates, WorldConfig config) {
        World w = scene(config);
        long[] h = new long[updates];
        for (int i = 0; i < updates; i++) {
            h[i] = w.update();
        }
        return h;
    }

    public static void main(String[] args) {
        boolean soft = args.length > 1 && args[1].equals("soft");
        long[] h = hashes(Integer.parseInt(args[0]), soft ? SOFT : LIGHT);
        StringBuilder out = new StringBuilder();
        for (int i = 0; i < h.length; i++) {
            out.append(i + 1).append(' ').append(StateHash.hex(h[i])).append('\n');
        }
        System.out.print(out);
    }
}
