package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Integrator;
import crappy.world.StateHash;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The scene's per-update hashes, for every integrator, in child JVMs: interpreter only
 * ({@code -Xint}), C1 only ({@code -XX:TieredStopAtLevel=1}) and C2 only
 * ({@code -XX:-TieredCompilation}), must equal this JVM's, on every JDK {@link Jdks} finds (the
 * running one and one of each other feature release installed beside it), with this test's class
 * path.
 */
class CrossJvmDeterminismTest {
    private static final int UPDATES = 300;

    static Stream<Arguments> jvms() {
        List<Arguments> out = new ArrayList<>();
        List<String> homes = Jdks.homes();
        for (String home : homes) {
            for (String flag : new String[] {"-Xint", "-XX:TieredStopAtLevel=1", "-XX:-TieredCompilation"}) {
                out.add(Arguments.of(home, flag));
            }
        }
        return out.stream();
    }

    @ParameterizedTest(name = "{1} on {0}")
    @MethodSource("jvms")
    void childJvmGivesTheSameHashAtEveryUpdate(String javaHome, String flag) throws Exception {
        List<String> expected = new ArrayList<>();
        for (Integrator integrator : Integrator.values()) {
            long[] hashes = DeterminismScene.hashes(DeterminismScene.light(integrator), UPDATES);
            for (int i = 0; i < hashes.length; i++) {
                expected.add(integrator + " " + (i + 1) + " " + StateHash.hex(hashes[i]));
            }
        }
        List<String> actual = runChild(javaHome, flag);
        assertEquals(expected.size(), actual.size(), "lines from the child JVM");
        for (int i = 0; i < expected.size(); i++) {
            assertEquals(expected.get(i), actual.get(i), "first divergence under " + flag + " on " + javaHome);
        }
    }

    private static List<String> runChild(String javaHome, String flag) throws IOException, InterruptedException {
        Path out = Files.createTempFile("crappy-hashes", ".txt");
        try {
            ProcessBuilder pb = new ProcessBuilder(Path.of(javaHome, "bin", "java").toString(), flag, "-cp",
                    System.getProperty("java.class.path"), HashRunner.class.getName(), Integer.toString(UPDATES));
            pb.redirectErrorStream(true);
            pb.redirectOutput(out.toFile());
            Process p = pb.start();
            boolean finished = p.waitFor(180, TimeUnit.SECONDS);
            if (!finished) {
                p.destroyForcibly();
            }
            assertTrue(finished, "child JVM " + flag + " did not finish in 180 s");
            List<String> lines = Files.readAllLines(out, StandardCharsets.UTF_8);
            assertEquals(0, p.exitValue(), "child JVM " + flag + " failed: " + String.join("\n", lines));
            return lines;
        } finally {
            Files.deleteIfExists(out);
        }
    }
}
