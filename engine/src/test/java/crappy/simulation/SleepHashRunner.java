package crappy.simulation;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * A sleeping scene for determinism checks: three stacks of four boxes and a ball fall asleep, a
 * shot wakes one stack, a support is removed, a connector and a body are added, and they fall
 * asleep again. Prints one "update hash" line per update: the child-JVM side of
 * {@link ContactDeterminismTest}; {@link SleepDeterminismTest} runs it in this JVM. No argument.
 */
public final class SleepHashRunner {
    static final int UPDATES = 480;
    private static final WorldConfig CONFIG = new WorldConfig(new Vec2(0.0, -10.0), 1.0 / 60.0, 1, 4, Integrator.RK4,
            new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION), SleepSettings.ON);

    /** The scene's bodies the script refers to. */
    record Scene(World world, Body support, Body anchor, Body lone) {
    }

    static Scene build(boolean skipping) {
        World w = new World(CONFIG);
        w.setStageSkipping(skipping);
        w.addBody(BodyDef.staticBody(PolygonShape.box(30.0, 0.5)).withPosition(0.0, -0.5));
        Body support = null;
        for (int stack = 0; stack < 3; stack++) {
            for (int level = 0; level < 4; level++) {
                Body b = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5))
                        .withPosition(-6.0 + 6.0 * stack, 0.5 + level));
                if (stack == 2 && level == 0) {
                    support = b;
                }
            }
        }
        Body anchor = w.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(-12.0, 6.0));
        Body lone = w.addBody(BodyDef.dynamic(CircleShape.of(0.4)).withPosition(-12.0, 0.4));
        return new Scene(w, support, anchor, lone);
    }

    /** The scripted disturbances, by the update about to run (1-based). */
    private static void script(Scene s, int update) {
        World w = s.world();
        if (update == 150) {
            w.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(-10.0, 2.0).withVelocity(12.0, 0.0));
        } else if (update == 250) {
            w.removeBody(s.support());
        } else if (update == 300) {
            w.addConnector(ConnectorDef.between(s.anchor(), s.lone(), 50.0).withDamping(5.0));
        } else if (update == 330) {
            w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0.0, 8.0));
        }
    }

    static long[] run(Scene s, int from, int to) {
        long[] hashes = new long[to - from];
        for (int u = from; u < to; u++) {
            script(s, u + 1);
            hashes[u - from] = s.world().update();
        }
        return hashes;
    }

    /** The hash after every update of the whole script, with stage skipping on. */
    static long[] hashes() {
        return run(build(true), 0, UPDATES);
    }

    public static void main(String[] args) {
        long[] h = hashes();
        StringBuilder out = new StringBuilder();
        for (int i = 0; i < h.length; i++) {
            out.append(i + 1).append(' ').append(StateHash.hex(h[i])).append('\n');
        }
        System.out.print(out);
    }
}
