package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import spacetow.files.OutputFile;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * Every command that writes a file, against the ways its output can be wrong that the hostile
 * corpus does not plant (spacetow.cli.hostile.HostileWritersTest runs every writer against the
 * corpus: devices, FIFOs, directories, links at the output and beside it, its own inputs, an
 * output another process holds): the output exists (without and with --force), its folder is
 * missing, it cannot be written; a second recorder while a real one runs, and a recording stopped
 * by a signal. A refusal exits 2 with one line and leaves every file as it was, with nothing added.
 */
class OutputSafetyTest {
    @TempDir
    static Path inputs;

    @TempDir
    Path dir;

    /** One writing command: its arguments for an output, the input an output may collide with. */
    private record Writer(String name, Function<Path, List<String>> args, Path input, boolean runsHeadless) {
        String[] with(Path out, String... extra) {
            List<String> all = new ArrayList<>(args.apply(out));
            all.addAll(Arrays.asList(extra));
            return all.toArray(String[]::new);
        }
    }

    private static Path script;
    private static Path scene;
    private static Path trace;
    private static Path sameTrace;
    private static Path json;

    @BeforeAll
    static void inputFiles() throws IOException {
        WriterInputs made = WriterInputs.in(inputs);
        script = made.script();
        scene = made.scene();
        trace = made.trace();
        sameTrace = Files.copy(trace, inputs.resolve("level1-copy.mcap"));
        json = made.conformanceJson();
    }


    private static List<Writer> writers() {
        return List.of(
                new Writer("record", out -> List.of("record", "--level", "1", "--input", script.toString(), "--out",
                        out.toString()), script, true),
                new Writer("sim", out -> List.of("sim", scene.toString(), "--updates", "20", "-o", out.toString()),
                        scene, true),
                new Writer("diff --plot", out -> List.of("diff", trace.toString(), sameTrace.toString(), "--plot",
                        out.toString()), trace, true),
                new Writer("render", out -> List.of("render", trace.toString(), "--update", "5", "-o", out.toString()),
                        trace, true),
                new Writer("mcap recover", out -> List.of("mcap", "recover", trace.toString(), out.toString()), trace,
                        true),
                new Writer("mcap conformance write", out -> List.of("mcap", "conformance", "write", json.toString(),
                        "-o", out.toString()), json, true),
                new Writer("play --record", out -> List.of("play", "--record", out.toString()), null, false));
    }

    /** Every file under {@code root} with its bytes (links as their target), to show nothing changed. */
    private static Map<String, String> snapshot(Path root) throws IOException {
        Map<String, String> files = new TreeMap<>();
        try (Stream<Path> all = Files.walk(root)) {
            for (Path p : all.sorted().toList()) {
                String key = root.relativize(p).toString();
                if (Files.isSymbolicLink(p)) {
                    files.put(key, "-> " + Files.readSymbolicLink(p));
                } else if (Files.isRegularFile(p)) {
                    files.put(key, Arrays.toString(Files.readAllBytes(p)));
                } else {
                    files.put(key, Files.isDirectory(p) ? "dir" : "special");
                }
            }
        }
        return files;
    }

    private static void assertRefused(Path dir, Writer w, String[] args, String expected) throws IOException {
        Map<String, String> before = snapshot(dir);
        Map<String, String> inputsBefore = snapshot(inputs);
        CliRun r = run(args);
        assertEquals(ExitCode.BAD_INPUT, r.code(), w.name() + ": " + r.out() + r.err());
        assertEquals(1, r.err().strip().lines().count(), w.name() + ": one line: " + r.err());
        assertTrue(r.err().contains(expected), w.name() + ": expected '" + expected + "' in " + r.err());
        assertEquals(before, snapshot(dir), w.name() + ": the output folder is as it was");
        assertEquals(inputsBefore, snapshot(inputs), w.name() + ": the inputs are as they were");
    }

    private static void assertWritten(Writer w, CliRun r, Path out) {
        assertEquals(ExitCode.OK, r.code(), w.name() + ": " + r.out() + r.err());
        assertTrue(Files.isRegularFile(out), w.name() + " wrote " + out);
    }

    /** One dynamic test per writer, each in a folder of its own under {@link #dir}. */
    private Stream<DynamicTest> each(String what, ThrowingCase body) {
        return writers().stream().map(w -> DynamicTest.dynamicTest(w.name() + ": " + what,
                () -> body.run(w, Files.createDirectory(dir.resolve(w.name().replace(' ', '-'))))));
    }

    private interface ThrowingCase {
        void run(Writer w, Path dir) throws Exception;
    }

    @TestFactory
    Stream<DynamicTest> anExistingOutputIsReplacedOnlyWithForce() {
        return each("output exists", (w, dir) -> {
            Path out = Files.writeString(dir.resolve("existing.out"), "keep me");
            assertRefused(dir, w, w.with(out), "existing.out already exists; pass -f/--force to replace it");
            if (w.runsHeadless()) {
                assertWritten(w, run(w.with(out, "-f")), out);
                assertFalse(Files.readString(out, java.nio.charset.StandardCharsets.ISO_8859_1).equals("keep me"));
            }
        });
    }

    @TestFactory
    Stream<DynamicTest> anOutputInAMissingFolderIsRefused() {
        return each("output folder missing", (w, dir) -> assertRefused(dir, w, w.with(dir.resolve("nowhere").resolve("x.out")),
                "directory " + dir.resolve("nowhere") + " does not exist"));
    }

    @TestFactory
    Stream<DynamicTest> anOutputThatCannotBeWrittenIsRefusedBeforeTheWork() {
        return each("output not writable", (w, dir) -> {
            Path readOnly = Files.createDirectory(dir.resolve("read-only"));
            Path folder = readOnly.toFile().setWritable(false, false) && !Files.isWritable(readOnly) ? readOnly
                    : Path.of("/sys");
            assumeTrue(Files.isDirectory(folder), "no folder this user cannot write");
            try {
                assertRefused(dir, w, w.with(folder.resolve("x.out")), "x.out: cannot write in " + folder);
            } finally {
                readOnly.toFile().setWritable(true, false);
            }
        });
    }

    /** Starts a long recording to {@code out} in a child JVM and returns once it is writing. */
    private Process longRecording(Path out) throws Exception {
        List<String> command = List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), "spacetow.cli.Main", "sim", scene.toString(), "--updates",
                "50000000", "--state-every", "100000", "--keyframe-every", "0", "--out", out.toString());
        Process child = new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(dir.resolve("child.log").toFile()).start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (!writing(out) && child.isAlive() && System.nanoTime() < deadline) {
            Thread.sleep(5);
        }
        assertTrue(writing(out), "the recording never started: " + Files.readString(dir.resolve("child.log")));
        return child;
    }

    /** The recording to {@code out} has started: its unique {@code .partial} file exists. */
    static boolean writing(Path out) throws IOException {
        try (Stream<Path> files = Files.list(out.getParent())) {
            return files.anyMatch(p -> p.getFileName().toString().matches(out.getFileName() + "\\.[0-9a-f]{8}\\.partial"));
        }
    }

    /** The child's last line once it has exited, and its exit code. */
    private String ended(Process child) throws Exception {
        assertTrue(child.waitFor(60, TimeUnit.SECONDS), "the recording did not stop");
        List<String> lines = Files.readAllLines(dir.resolve("child.log"));
        return child.exitValue() + " " + (lines.isEmpty() ? "" : lines.get(lines.size() - 1));
    }

    @Test
    void aSecondRecorderInAnotherProcessIsRefusedAndATerminatedOneSaysWhatItKept() throws Exception {
        Path out = dir.resolve("busy.mcap");
        Process first = longRecording(out);
        try {
            CliRun second = run("sim", scene.toString(), "--updates", "10", "--out", out.toString(), "--force");
            assertEquals(ExitCode.BAD_INPUT, second.code(), second.out() + second.err());
            assertEquals("spacetow: --out " + out + " is in use by another process (pid " + first.pid()
                    + "); try again when it has finished", second.err().strip());
            first.destroy();
            String last = ended(first);
            assertTrue(last.matches("143 stopped by SIGTERM: kept [0-9]+ of 50000000 updates in "
                    + java.util.regex.Pattern.quote(out.toString()) + " \\(a complete trace\\), final hash [0-9a-f]{16}"), last);
        } finally {
            first.destroyForcibly();
        }
        assertStoppedTrace(out);
        CliRun after = run("sim", scene.toString(), "--updates", "10", "--out", out.toString(), "--force");
        assertEquals(ExitCode.OK, after.code(), "the lock went with the process: " + after.err());
    }

    @Test
    void ctrlCStopsWithExit130AndSaysWhatWasKept() throws Exception {
        Path out = dir.resolve("interrupted.mcap");
        Process child = longRecording(out);
        try {
            Process kill = new ProcessBuilder("kill", "-INT", Long.toString(child.pid())).start();
            assertEquals(0, kill.waitFor());
            String last = ended(child);
            assertTrue(last.startsWith("130 stopped by SIGINT: kept "), last);
            assertTrue(last.contains(" of 50000000 updates in " + out + " (a complete trace)"), last);
        } finally {
            child.destroyForcibly();
        }
        assertStoppedTrace(out);
    }

    /** A stopped recording is a complete trace at its output, with no temporary file left beside it. */
    private void assertStoppedTrace(Path out) throws IOException {
        Trace trace = TraceReader.read(out);
        assertTrue(trace.updates() > 0 && trace.updates() < 50_000_000L, "kept " + trace.updates());
        assertEquals(trace.updates(), trace.states().lastKey(), "the last update kept has its state");
        assertFalse(writing(out), "no .partial file is left");
    }

    @TestFactory
    Stream<DynamicTest> aWrittenOutputLeavesNoTemporaryOrLockFile() {
        return each("clean success", (w, dir) -> {
            assumeTrue(w.runsHeadless(), "needs a display");
            Path out = dir.resolve("clean.out");
            assertWritten(w, run(w.with(out)), out);
            try (Stream<Path> left = Files.list(dir)) {
                assertEquals(List.of(out), left.toList());
            }
        });
    }
}
