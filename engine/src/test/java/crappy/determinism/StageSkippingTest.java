package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Stage skipping must not change a single bit: the same scene with skipping on (the default) and
 * off gives the same hash after every update. The scene exercises what skipping reuses or leaves
 * out: a phase without connectors (forces reused through the update), a connector added and
 * removed again, programmer forces on some updates only, a body added mid-run, static bodies, and
 * bodies whose masks let them collide with nothing. A second scene puts everything to sleep: the
 * updates in which every body sleeps skip their iterations while skipping is on (nothing moves)
 * and run them while it is off (static bodies are simulated then), and the bodies woken later by a
 * falling ball must not tell the difference.
 */
class StageSkippingTest {
    private static final int UPDATES = 160;

    @ParameterizedTest
    @EnumSource(Integrator.class)
    void skippingUnusedStagesChangesNoBit(Integrator integrator) {
        WorldConfig config = WorldConfig.DEFAULT.withIterations(10).withIntegrator(integrator);
        long[] skipped = run(config, true);
        long[] full = run(config, false);
        for (int i = 0; i < UPDATES; i++) {
            assertEquals(StateHash.hex(full[i]), StateHash.hex(skipped[i]), integrator + " update " + (i + 1));
        }
    }

    @ParameterizedTest(name = "soft step {0}")
    @ValueSource(booleans = {false, true})
    void skippingTheIterationsOfAnAllAsleepUpdateChangesNoBit(boolean soft) {
        ContactSettings contacts = ContactSettings.DEFAULT.withSoftStep(soft ? SoftStep.ON : SoftStep.OFF);
        WorldConfig config = WorldConfig.DEFAULT.withDeltaT(1.0 / 60.0).withIterations(soft ? 1 : 4).withSubsteps(4)
                .withContacts(contacts).withSleep(SleepSettings.ON);
        long[] skipped = runUntilAsleepThenWake(config, true);
        long[] full = runUntilAsleepThenWake(config, false);
        for (int i = 0; i < SLEEP_UPDATES; i++) {
            assertEquals(StateHash.hex(full[i]), StateHash.hex(skipped[i]), "soft " + soft + " update " + (i + 1));
        }
    }

    private static final int SLEEP_UPDATES = 420;
    private static final int WAKE_AT = 300;

    /** A box stack that falls asleep; a ball added at {@link #WAKE_AT} lands on it and wakes it. */
    private static long[] runUntilAsleepThenWake(WorldConfig config, boolean skipping) {
        World world = new World(config);
        world.setStageSkipping(skipping);
        world.addBody(BodyDef.staticBody(PolygonShape.box(5, 0.5)).withPosition(0, -0.5));
        Body lower = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0.5));
        Body upper = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0.1, 1.5));
        long[] hashes = new long[SLEEP_UPDATES];
        boolean woken = false;
        for (int u = 0; u < SLEEP_UPDATES; u++) {
            if (u == WAKE_AT) {
                assertEquals(true, lower.isAsleep() && upper.isAsleep(), "the stack sleeps before the ball comes");
                world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(0.3, 4).withVelocity(0, -3));
            }
            hashes[u] = world.update();
            woken |= u >= WAKE_AT && !upper.isAsleep();
        }
        assertEquals(true, woken, "the ball wakes the stack");
        return hashes;
    }

    private static long[] run(WorldConfig config, boolean skipping) {
        World world = new World(config);
        world.setStageSkipping(skipping);
        world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-10, 0), new Vec2(10, 0), 0.5)));
        world.addBody(BodyDef.staticBody(PolygonShape.box(0.5, 3)).withPosition(-6, 3));
        Body anchor = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(3, 6));
        Body box = world.addBody(BodyDef.dynamic(PolygonShape.box(0.4, 0.3)).withPosition(-2, 2).withAngle(0.3));
        Body ball = world.addBody(BodyDef.dynamic(CircleShape.of(0.3)).withPosition(2, 3).withVelocity(-1, 0));
        world.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0, 4).withTags(2, 0));
        world.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(1, 5).withTags(0, -1));
        long[] hashes = new long[UPDATES];
        Connector rope = null;
        for (int u = 0; u < UPDATES; u++) {
            if (u % 7 == 0) {
                box.applyForce(3.0, 1.0);
                ball.applyTorque(0.2);
            }
            if (u == 40) {
                rope = world.addConnector(ConnectorDef.between(anchor, ball, 200).withDamping(2));
            }
            if (u == 90) {
                world.removeConnector(rope);
            }
            if (u == 100) {
                world.addBody(BodyDef.dynamic(PolygonShape.box(0.2, 0.2)).withPosition(-3, 5).withAngularVelocity(1));
            }
            hashes[u] = world.update();
        }
        return hashes;
    }
}
