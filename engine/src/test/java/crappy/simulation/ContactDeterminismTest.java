package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.determinism.ChildJvms;
import crappy.world.StateHash;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The contact scene of {@link ContactHashRunner} gives the same hash at every update in this JVM
 * and in child JVMs run interpreter-only, C1-only and C2-only (and on every JDK listed in
 * {@code crappy.test.extraJavaHomes}), and its final hash is pinned, with the iteration mode and
 * with the soft step; so does the sleeping scene of {@link SleepHashRunner}.
 */
class ContactDeterminismTest {
    private static final int UPDATES = 100;
    /** Update 100 of the contact scene; changes only when contact behaviour is changed on purpose. */
    private static final String PINNED = "fdd1be5694f82b53";
    /** Update 100 of the same scene with the soft step ({@link ContactHashRunner#SOFT}). */
    private static final String PINNED_SOFT = "6aca5ab488ff97aa";

    @Test
    void pinnedHash() {
        long[] h = ContactHashRunner.hashes(UPDATES);
        String actual = StateHash.hex(h[UPDATES - 1]);
        System.out.println("contact scene hash at update " + UPDATES + ": " + actual);
        assertEquals(PINNED, actual, "contact scene hash changed; if the change is intended, pin " + actual);
    }

    @Test
    void pinnedSoftStepHash() {
        long[] h = ContactHashRunner.hashes(UPDATES, ContactHashRunner.SOFT);
        String actual = StateHash.hex(h[UPDATES - 1]);
        System.out.println("contact scene hash with the soft step at update " + UPDATES + ": " + actual);
        assertEquals(PINNED_SOFT, actual, "soft-step contact scene hash changed; if the change is intended, pin " + actual);
    }

    /** The soft step integrates inside the contact solve and leaves trig stale between sub-steps: the same bits in every JIT mode. */
    @ParameterizedTest(name = "{1} on {0}")
    @MethodSource("crappy.determinism.ChildJvms#jvms")
    void childJvmGivesTheSameHashesWithTheSoftStep(String javaHome, String flag) throws Exception {
        assertChildAgrees(javaHome, flag, ContactHashRunner.hashes(UPDATES, ContactHashRunner.SOFT),
                ContactHashRunner.class.getName(), Integer.toString(UPDATES), "soft");
    }

    @ParameterizedTest(name = "{1} on {0}")
    @MethodSource("crappy.determinism.ChildJvms#jvms")
    void childJvmGivesTheSameHashes(String javaHome, String flag) throws Exception {
        assertChildAgrees(javaHome, flag, ContactHashRunner.hashes(UPDATES), ContactHashRunner.class.getName(),
                Integer.toString(UPDATES));
    }

    /** The sleeping scene of {@link SleepHashRunner}: falling asleep, waking and restoring sleep state across JIT modes. */
    @ParameterizedTest(name = "{1} on {0}")
    @MethodSource("crappy.determinism.ChildJvms#jvms")
    void childJvmGivesTheSameHashesWithSleepers(String javaHome, String flag) throws Exception {
        assertChildAgrees(javaHome, flag, SleepHashRunner.hashes(), SleepHashRunner.class.getName());
    }

    /** Runs {@code runner} in a child JVM and compares its "update hash" lines with {@code h}. */
    private static void assertChildAgrees(String javaHome, String flag, long[] h, String... runner) throws Exception {
        List<String> lines = ChildJvms.run(javaHome, flag, runner);
        assertEquals(h.length, lines.size(), "lines from the child JVM");
        for (int i = 0; i < h.length; i++) {
            assertEquals((i + 1) + " " + StateHash.hex(h[i]), lines.get(i),
                    "first divergence under " + flag + " on " + javaHome);
        }
    }
}
