package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
import crappy.world.WorldState;
import org.junit.jupiter.api.Test;

/**
 * Sleeping keeps the determinism contract: a scene where stacks fall asleep, are woken by a shot,
 * lose a support, gain a body and a connector, and fall asleep again gives the same hashes on every
 * run, with stage skipping on or off, and after a restore from any of a series of captured states
 * (taken while some bodies sleep and others move). The hash covers the sleep state.
 */
class SleepDeterminismTest {
    private static final int UPDATES = 480;
    /** The scene's hash after its last update; a change to sleeping's rules moves it, deliberately or not. */
    private static final String PINNED = "737132e6fac1807a";
    private static final WorldConfig CONFIG = new WorldConfig(new Vec2(0.0, -10.0), 1.0 / 60.0, 1, 4, Integrator.RK4,
            new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION), SleepSettings.ON);

    /** The scene's bodies the script refers to. */
    private record Scene(World world, Body support, Body anchor, Body lone) {
    }

    private static Scene build(boolean skipping) {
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

    private static long[] run(Scene s, int from, int to) {
        long[] hashes = new long[to - from];
        for (int u = from; u < to; u++) {
            script(s, u + 1);
            hashes[u - from] = s.world().update();
        }
        return hashes;
    }

    @Test
    void runsAgreeAndTheScriptBothSleepsAndWakes() {
        Scene first = build(true);
        int mostAsleep = 0;
        int fewestAfterPeak = Integer.MAX_VALUE;
        long[] a = new long[UPDATES];
        for (int u = 0; u < UPDATES; u++) {
            a[u] = run(first, u, u + 1)[0];
            int asleep = asleep(first.world());
            mostAsleep = Math.max(mostAsleep, asleep);
            if (mostAsleep >= 12) {
                fewestAfterPeak = Math.min(fewestAfterPeak, asleep);
            }
        }
        assertTrue(mostAsleep >= 12, "the stacks fell asleep: at most " + mostAsleep + " asleep");
        assertTrue(fewestAfterPeak < mostAsleep, "something woke them again");
        long[] b = run(build(true), 0, UPDATES);
        for (int u = 0; u < UPDATES; u++) {
            assertEquals(StateHash.hex(a[u]), StateHash.hex(b[u]), "update " + (u + 1));
        }
    }

    @Test
    void pinnedFinalHash() {
        long[] h = run(build(true), 0, UPDATES);
        String actual = StateHash.hex(h[UPDATES - 1]);
        System.out.println("sleep scene final hash " + actual);
        assertEquals(PINNED, actual, "sleep scene hash changed; if the change is intended, pin " + actual);
    }

    @Test
    void stageSkippingChangesNoBitWithSleepers() {
        long[] skipped = run(build(true), 0, UPDATES);
        long[] full = run(build(false), 0, UPDATES);
        for (int u = 0; u < UPDATES; u++) {
            assertEquals(StateHash.hex(full[u]), StateHash.hex(skipped[u]), "update " + (u + 1));
        }
    }

    @Test
    void restoringAnyCapturedStateContinuesBitForBit() {
        long[] reference = run(build(true), 0, UPDATES);
        Scene s = build(true);
        for (int captureAt = 60; captureAt < UPDATES; captureAt += 60) {
            run(s, s.world().updateCount() == 0 ? 0 : (int) s.world().updateCount(), captureAt);
            WorldState state = s.world().capture();
            run(s, captureAt, Math.min(UPDATES, captureAt + 45));
            s.world().restore(state);
            assertEquals(captureAt, s.world().updateCount());
            long[] resumed = run(s, captureAt, Math.min(UPDATES, captureAt + 45));
            for (int i = 0; i < resumed.length; i++) {
                int update = captureAt + 1 + i;
                assertEquals(StateHash.hex(reference[update - 1]), StateHash.hex(resumed[i]), "update " + update
                        + " after restoring the state of update " + captureAt);
            }
            s.world().restore(state);
        }
    }

    @Test
    void theHashCoversTheSleepStateAndMatchesThePlainFormula() {
        Scene s = build(true);
        run(s, 0, 140);
        World w = s.world();
        assertTrue(asleep(w) > 0, "some bodies are asleep by update 140");
        assertEquals(StateHash.of(w.updateCount(), w.bodies()), w.stateHash(), "tabulated hash = plain formula");
        Body sleeper = w.bodies().stream().filter(Body::isAsleep).findFirst().orElseThrow();
        sleeper.wake(); // the same positions and velocities, only the sleep state differs
        assertNotEquals(w.stateHash(), StateHash.of(w.updateCount(), w.bodies()));
    }

    private static int asleep(World w) {
        int n = 0;
        for (Body b : w.bodies()) {
            n += b.isAsleep() ? 1 : 0;
        }
        return n;
    }
}
