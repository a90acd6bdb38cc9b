package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldState;
import org.junit.jupiter.api.Test;

/**
 * Sleeping keeps the determinism contract: a scene where stacks fall asleep, are woken by a shot,
 * lose a support, gain a body and a connector, and fall asleep again gives the same hashes on every
 * run, with stage skipping on or off, and after a restore from any of a series of captured states
 * (taken while some bodies sleep and others move). The hash covers the sleep state. The scene is
 * {@link SleepHashRunner}'s; {@link ContactDeterminismTest} runs it in child JVMs too.
 */
class SleepDeterminismTest {
    private static final int UPDATES = SleepHashRunner.UPDATES;
    /** The scene's hash after its last update; a change to sleeping's rules moves it, deliberately or not. */
    private static final String PINNED = "033721cc34ddc5d5";

    @Test
    void runsAgreeAndTheScriptBothSleepsAndWakes() {
        SleepHashRunner.Scene first = SleepHashRunner.build(true);
        int mostAsleep = 0;
        int fewestAfterPeak = Integer.MAX_VALUE;
        long[] a = new long[UPDATES];
        for (int u = 0; u < UPDATES; u++) {
            a[u] = SleepHashRunner.run(first, u, u + 1)[0];
            int asleep = asleep(first.world());
            mostAsleep = Math.max(mostAsleep, asleep);
            if (mostAsleep >= 12) {
                fewestAfterPeak = Math.min(fewestAfterPeak, asleep);
            }
        }
        assertTrue(mostAsleep >= 12, "the stacks fell asleep: at most " + mostAsleep + " asleep");
        assertTrue(fewestAfterPeak < mostAsleep, "something woke them again");
        long[] b = SleepHashRunner.run(SleepHashRunner.build(true), 0, UPDATES);
        for (int u = 0; u < UPDATES; u++) {
            assertEquals(StateHash.hex(a[u]), StateHash.hex(b[u]), "update " + (u + 1));
        }
    }

    @Test
    void pinnedFinalHash() {
        long[] h = SleepHashRunner.run(SleepHashRunner.build(true), 0, UPDATES);
        String actual = StateHash.hex(h[UPDATES - 1]);
        System.out.println("sleep scene final hash " + actual);
        assertEquals(PINNED, actual, "sleep scene hash changed; if the change is intended, pin " + actual);
    }

    @Test
    void stageSkippingChangesNoBitWithSleepers() {
        long[] skipped = SleepHashRunner.run(SleepHashRunner.build(true), 0, UPDATES);
        long[] full = SleepHashRunner.run(SleepHashRunner.build(false), 0, UPDATES);
        for (int u = 0; u < UPDATES; u++) {
            assertEquals(StateHash.hex(full[u]), StateHash.hex(skipped[u]), "update " + (u + 1));
        }
    }

    @Test
    void restoringAnyCapturedStateContinuesBitForBit() {
        long[] reference = SleepHashRunner.run(SleepHashRunner.build(true), 0, UPDATES);
        SleepHashRunner.Scene s = SleepHashRunner.build(true);
        for (int captureAt = 60; captureAt < UPDATES; captureAt += 60) {
            SleepHashRunner.run(s, s.world().updateCount() == 0 ? 0 : (int) s.world().updateCount(), captureAt);
            WorldState state = s.world().capture();
            SleepHashRunner.run(s, captureAt, Math.min(UPDATES, captureAt + 45));
            s.world().restore(state);
            assertEquals(captureAt, s.world().updateCount());
            long[] resumed = SleepHashRunner.run(s, captureAt, Math.min(UPDATES, captureAt + 45));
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
        SleepHashRunner.Scene s = SleepHashRunner.build(true);
        SleepHashRunner.run(s, 0, 140);
        World w = s.world();
        assertTrue(asleep(w) > 0, "some bodies are asleep by update 140");
        assertEquals(StateHash.of(w.updateCount(), w.bodies()), w.stateHash(), "incremental hash = plain formula");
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
