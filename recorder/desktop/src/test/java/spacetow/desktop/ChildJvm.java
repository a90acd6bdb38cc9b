package spacetow.desktop;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/** Runs a main class of this test class path in a new JVM, with its own environment, and captures its output. */
final class ChildJvm {
    /** What the child printed (standard output and error together) and its exit code. */
    record Result(int exitCode, String output) {
    }

    private ChildJvm() {
    }

    /**
     * Runs {@code mainClass args} with {@code jvmOptions}; {@code display} is its DISPLAY, or null
     * to remove DISPLAY from its environment. Fails after {@code timeoutSeconds}.
     */
    static Result run(String display, List<String> jvmOptions, String mainClass, long timeoutSeconds, String... args)
            throws IOException, InterruptedException {
        return run(display, Map.of(), jvmOptions, mainClass, timeoutSeconds, args);
    }

    /** As above, with {@code environment} added to the child's environment. */
    static Result run(String display, Map<String, String> environment, List<String> jvmOptions, String mainClass,
            long timeoutSeconds, String... args) throws IOException, InterruptedException {
        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.addAll(jvmOptions);
        command.add("-cp");
        command.add(System.getProperty("java.class.path"));
        command.add(mainClass);
        command.addAll(List.of(args));
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true);
        Map<String, String> env = builder.environment();
        env.putAll(environment);
        if (display == null) {
            env.remove("DISPLAY");
        } else {
            env.put("DISPLAY", display);
        }
        // Output goes to a file, so a child that hangs cannot block the test on a full pipe.
        Path log = Files.createTempFile("spacetow-child-", ".log");
        try {
            builder.redirectOutput(log.toFile());
            Process process = builder.start();
            process.getOutputStream().close();
            if (!process.waitFor(timeoutSeconds, TimeUnit.SECONDS)) {
                process.destroyForcibly().waitFor(5, TimeUnit.SECONDS);
                throw new AssertionError("child JVM " + mainClass + " did not finish in " + timeoutSeconds + " s:\n"
                        + Files.readString(log, StandardCharsets.UTF_8));
            }
            return new Result(process.exitValue(), Files.readString(log, StandardCharsets.UTF_8));
        } finally {
            Files.deleteIfExists(log);
        }
    }
}
