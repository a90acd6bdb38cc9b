package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.params.provider.Arguments;

/**
 * Child JVMs for the cross-JVM determinism tests: every JDK {@link Jdks} finds (the running one
 * and one of each other feature release installed beside it), each interpreter only ({@code -Xint}), C1 only
 * ({@code -XX:TieredStopAtLevel=1}) and C2 only ({@code -XX:-TieredCompilation}), run on this test's
 * class path.
 */
public final class ChildJvms {
    private static final int TIMEOUT_SECONDS = 180;

    private ChildJvms() {
    }

    /** (java home, JIT flag) for every JDK and flag. */
    public static Stream<Arguments> jvms() {
        List<String> homes = Jdks.homes();
        List<Arguments> out = new ArrayList<>();
        for (String home : homes) {
            for (String flag : new String[] {"-Xint", "-XX:TieredStopAtLevel=1", "-XX:-TieredCompilation"}) {
                out.add(Arguments.of(home, flag));
            }
        }
        return out.stream();
    }

    /** The output lines of {@code mainClassAndArgs} run in the JVM of {@code javaHome} with {@code flag}; it must exit 0 within 180 s. */
    public static List<String> run(String javaHome, String flag, String... mainClassAndArgs)
            throws IOException, InterruptedException {
        Path out = Files.createTempFile("crappy-child-jvm", ".txt");
        try {
            List<String> command = new ArrayList<>(List.of(Path.of(javaHome, "bin", "java").toString(), flag, "-cp",
                    System.getProperty("java.class.path")));
            command.addAll(List.of(mainClassAndArgs));
            ProcessBuilder pb = new ProcessBuilder(command);
            pb.redirectErrorStream(true);
            pb.redirectOutput(out.toFile());
            Process p = pb.start();
            boolean finished = p.waitFor(TIMEOUT_SECONDS, TimeUnit.SECONDS);
            if (!finished) {
                p.destroyForcibly();
            }
            assertTrue(finished, "child JVM " + flag + " did not finish in " + TIMEOUT_SECONDS + " s");
            List<String> lines = Files.readAllLines(out, StandardCharsets.UTF_8);
            assertEquals(0, p.exitValue(), "child JVM " + flag + " failed: " + String.join("\n", lines));
            return lines;
        } finally {
            Files.deleteIfExists(out);
        }
    }
}
