package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Integrator;
import crappy.world.StateHash;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The scene's per-update hashes, for every integrator, in child JVMs: interpreter only
 * ({@code -Xint}), C1 only ({@code -XX:TieredStopAtLevel=1}) and C2 only
 * ({@code -XX:-TieredCompilation}), must equal this JVM's ({@link ChildJvms}).
 */
class CrossJvmDeterminismTest {
    private static final int UPDATES = 300;

    @ParameterizedTest(name = "{1} on {0}")
    @MethodSource("crappy.determinism.ChildJvms#jvms")
    void childJvmGivesTheSameHashAtEveryUpdate(String javaHome, String flag) throws Exception {
        List<String> expected = new ArrayList<>();
        for (Integrator integrator : Integrator.values()) {
            long[] hashes = DeterminismScene.hashes(DeterminismScene.light(integrator), UPDATES);
            for (int i = 0; i < hashes.length; i++) {
                expected.add(integrator + " " + (i + 1) + " " + StateHash.hex(hashes[i]));
            }
        }
        List<String> actual = ChildJvms.run(javaHome, flag, HashRunner.class.getName(), Integer.toString(UPDATES));
        assertEquals(expected.size(), actual.size(), "lines from the child JVM");
        for (int i = 0; i < expected.size(); i++) {
            assertEquals(expected.get(i), actual.get(i), "first divergence under " + flag + " on " + javaHome);
        }
    }
}
