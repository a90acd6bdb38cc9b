package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.BodyView;
import crappy.math.Vec2;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.input.Control;
import spacetow.input.InputFrame;
import spacetow.level.LevelDef;

/** Rules of the game that do not involve contacts: freezing, steering, fuel, the tow rope, interludes. */
class GameSessionRulesTest {
    private static final InputFrame UP = InputFrame.NONE.with(Control.THRUST);
    private static final InputFrame LEFT = InputFrame.NONE.with(Control.LEFT);
    private static final InputFrame RIGHT = InputFrame.NONE.with(Control.RIGHT);
    private static final InputFrame TOW = InputFrame.NONE.with(Control.TOW);
    private static final InputFrame ANY = InputFrame.NONE.with(Control.OTHER);

    private static LevelDef falling() {
        return TestLevels.open("[0, -0.95]", "[0, 0]", "[10, 10]", "{ \"start\": [90, -90], \"end\": [90, 90] }", "", "");
    }

    @Test
    void shipStaysFrozenUntilTheFirstDirectionalInput() {
        GameSession session = TestLevels.session(falling());
        session.step(InputFrame.NONE);
        Vec2 start = session.ship().position();
        for (InputFrame frame : List.of(InputFrame.NONE, TOW, ANY)) {
            for (int i = 0; i < 20; i++) {
                session.step(frame);
            }
        }
        assertTrue(session.isShipFrozen());
        assertTrue(session.ship().position().bitEquals(start), "a frozen ship does not fall");
        List<GameEvent> events = session.step(LEFT);
        assertFalse(session.isShipFrozen());
        assertEquals(List.of(new GameEvent.Unfrozen(61, Role.SHIP)), events);
        session.step(InputFrame.NONE);
        assertTrue(session.ship().position().y() < start.y(), "an unfrozen ship falls");
    }

    @Test
    void leftTurnsAnticlockwiseAndRightClockwise() {
        GameSession left = TestLevels.session(TestLevels.weightless("[10, 10]"));
        GameSession right = TestLevels.session(TestLevels.weightless("[10, 10]"));
        for (int i = 0; i < 10; i++) {
            left.step(LEFT);
            right.step(RIGHT);
        }
        assertTrue(left.ship().angularVelocity() > 0.0);
        assertTrue(right.ship().angularVelocity() < 0.0);
        // Same torque magnitude, same inertia: mirror images, to the bit.
        assertEquals(left.ship().angularVelocity(), -right.ship().angularVelocity(), 0.0);
    }

    @Test
    void angularVelocityGrowsAsTorqueOverInertia() {
        GameSession session = TestLevels.session(TestLevels.weightless("[10, 10]"));
        int n = 25;
        for (int i = 0; i < n; i++) {
            session.step(LEFT);
        }
        BodyView ship = session.ship();
        double expected = Rules.TURN_TORQUE / ship.inertia() * n * 0.02;
        // Constant torque: w = (T / I) t; the sum of 5000 sub-step increments rounds at ~1e-13 relative.
        assertEquals(expected, ship.angularVelocity(), 1e-10 * expected);
    }

    @Test
    void fuelCounterEqualsTheIntegratedThrustImpulse() {
        GameSession session = TestLevels.session(TestLevels.weightless("[10, 10]"));
        int thrusting = 0;
        for (int i = 0; i < 60; i++) {
            boolean burn = i % 3 != 0;
            session.step(burn ? UP : LEFT);
            thrusting += burn ? 1 : 0;
        }
        // Each thrusting update adds F·deltaT; straightBurnMomentumEqualsFuelUsed checks that this is
        // the impulse the engine really delivered.
        assertEquals(thrusting * Rules.THRUST_FORCE * 0.02, session.fuelUsed(), 1e-12);
        double sum = 0.0;
        for (GameEvent e : session.events()) {
            if (e instanceof GameEvent.FuelUsed f) {
                sum += f.impulse();
            }
        }
        assertEquals(session.fuelUsed(), sum, 0.0);
    }

    @Test
    void straightBurnMomentumEqualsFuelUsed() {
        GameSession session = TestLevels.session(TestLevels.weightless("[10, 10]"));
        for (int i = 0; i < 40; i++) {
            session.step(UP);
        }
        BodyView ship = session.ship();
        double momentum = ship.mass() * ship.velocity().length();
        // Impulse = ∫F dt = m·Δv exactly for a constant force; 8000 sub-step additions round at ~1e-12 relative.
        assertEquals(session.fuelUsed(), momentum, 1e-10 * momentum);
        assertEquals(0.0, ship.velocity().x(), 0.0, "thrust along +y only: the ship never turned");
    }

    @Test
    void towRopeAttachesOnlyWithinRange() {
        GameSession far = TestLevels.session(TestLevels.weightless("[0, -2]"));
        far.step(TOW);
        assertFalse(far.isTowing(), "2 units away is out of range");
        GameSession near = TestLevels.session(TestLevels.weightless("[0, -1]"));
        List<GameEvent> events = near.step(TOW);
        assertTrue(near.isTowing());
        GameEvent.TowAttached attached = (GameEvent.TowAttached) events.get(0);
        assertEquals(0, attached.update());
        // Anchor is the rear of the ship, 0.18 below its origin; the payload's centre is 1 below.
        assertEquals(1.0 - 0.18, attached.length(), 1e-15);
        assertEquals(new GameEvent.Unfrozen(0, Role.PAYLOAD), events.get(1));
        assertFalse(near.isPayloadFrozen());
    }

    @Test
    void payloadStraightBehindGivesNoTorque() {
        GameSession session = TestLevels.session(TestLevels.weightless("[0, -1]"));
        session.step(TOW);
        for (int i = 0; i < 100; i++) {
            session.step(UP);
        }
        // Thrust, rope and anchor all lie on the ship's axis: no lever arm, so no turn at all.
        assertEquals(0.0, session.ship().angularVelocity(), 0.0);
        assertTrue(session.payload().velocity().y() > 0.0, "the payload is being towed");
    }

    @Test
    void towingSidewaysTurnsTheShipThroughItsOffCentreAnchor() {
        GameSession session = TestLevels.session(TestLevels.weightless("[0.8, -0.8]"));
        session.step(TOW);
        for (int i = 0; i < 40; i++) {
            session.step(UP);
        }
        // The payload is below and to the right; the taut rope pulls the anchor (below the centroid)
        // to the right, r × F = (0, -0.167) × (+Fx, -Fy) > 0: the ship turns anticlockwise.
        assertTrue(session.ship().angularVelocity() > 1e-3, "w = " + session.ship().angularVelocity());
        assertTrue(session.ship().angle() > 0.0);
    }

    @Test
    void interludeIsShownOnceWhenTheShipEntersItsRegion() {
        LevelDef level = TestLevels.open("[0, 0]", "[0, 0]", "[10, 10]", "{ \"start\": [90, -90], \"end\": [90, 90] }",
                "", "{ \"id\": \"hello\", \"region\": { \"min\": [-1, 2], \"max\": [1, 3] }, \"lines\": [\"hi\"] }");
        GameSession session = TestLevels.session(level);
        int shownAt = -1;
        for (int i = 0; i < 200 && session.ship().position().y() < 4.0; i++) {
            for (GameEvent e : session.step(i < 30 ? UP : InputFrame.NONE)) {
                if (e instanceof GameEvent.InterludeShown shown) {
                    assertEquals(-1, shownAt, "shown twice");
                    assertEquals("hello", shown.id());
                    shownAt = shown.update();
                }
            }
            if (shownAt >= 0 && session.ship().centerOfMass().y() < 3.0) {
                assertEquals("hello", session.currentInterlude().id());
            }
        }
        assertTrue(shownAt > 0);
        assertEquals(null, session.currentInterlude(), "out of the region again");
    }

    @Test
    void sameFramesGiveTheSameHashes() {
        long[] a = run();
        long[] b = run();
        assertEquals(a.length, b.length);
        for (int i = 0; i < a.length; i++) {
            assertEquals(a[i], b[i], "update " + i);
        }
        assertNotEquals(a[10], a[11]);
    }

    private static long[] run() {
        GameSession session = TestLevels.session(TestLevels.weightless("[0.8, -0.8]"));
        long[] hashes = new long[120];
        for (int i = 0; i < hashes.length; i++) {
            session.step(i == 0 ? TOW : i % 7 == 0 ? LEFT : UP);
            hashes[i] = session.stateHash();
        }
        return hashes;
    }

    @Test
    void respawnNeedsAFreshKeyPressAfterTheCrash() {
        // A floor one unit below the start; the ship falls onto it while left is held throughout.
        LevelDef level = TestLevels.open("[0, -0.95]", "[0, 0]", "[10, 10]", "{ \"start\": [90, -90], \"end\": [90, 90] }",
                "{ \"kind\": \"edge\", \"start\": [-5, -1], \"end\": [5, -1], \"depth\": 0.5 }", "");
        GameSession session = TestLevels.session(level);
        while (session.phase() == Phase.PLAYING && session.updates() < 300) {
            session.step(LEFT);
        }
        assertEquals(Phase.CRASHED, session.phase());
        for (int i = 0; i < 20; i++) {
            session.step(LEFT);
        }
        assertEquals(Phase.CRASHED, session.phase(), "a key held since before the crash does not respawn");
        session.step(InputFrame.NONE);
        int pressAt = session.updates();
        List<GameEvent> events = session.step(ANY);
        assertEquals(List.of(new GameEvent.Respawn(pressAt)), events);
        assertEquals(Phase.PLAYING, session.phase());
        assertTrue(session.isShipFrozen() && session.isPayloadFrozen());
        session.step(InputFrame.NONE);
        assertTrue(session.ship().position().bitEquals(new Vec2(0.0, 0.0)), "back at the start pose, frozen");
    }

    @Test
    void bodiesAreNamedByTheirRole() {
        GameSession session = TestLevels.session(TestLevels.weightless("[10, 10]"));
        session.step(InputFrame.NONE);
        assertEquals("ship", session.roleOf(session.ship().id()));
        assertEquals("payload", session.roleOf(session.payload().id()));
        assertEquals("walls", session.roleOf(0));
        assertEquals("finish_line", session.roleOf(session.ship().id() - 1));
        assertEquals(null, session.roleOf(999));
    }
}
