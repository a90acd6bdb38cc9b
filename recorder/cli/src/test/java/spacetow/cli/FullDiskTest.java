package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;

/**
 * Every command that writes, onto a full disk: it exits 2 with one line naming its output and the
 * operating system's reason, and leaves nothing at the output path and no temporary file beside
 * it. The disk fills in two ways: a small tmpfs filled to the brim (the real thing; needs the
 * right to mount, so skipped with the reason where it is missing) and the CLI's simulated full
 * disk (spacetow.files.SimulatedFullDisk), which always runs. Each command runs in a child JVM
 * so the simulation never reaches the other tests. The golden commands that write into golden/
 * ({@code golden update}, {@code golden accept}) run against a repository of their own: one line
 * with the reason, exit 2, and every file of the repository (golden/, its pending folder) exactly
 * as it was.
 */
class FullDiskTest {
    @TempDir
    static Path inputs;

    @TempDir
    static Path scratch;

    private static Path script;
    private static Path scene;
    private static Path trace;
    private static Path formatOne;
    private static Path json;
    private static Path tmpfs;

    /** One writing command, given the output it writes (a file, or a folder for bench accuracy). */
    private record Writer(String name, Function<Path, List<String>> args) {
    }

    /** A golden command run against a repository; {@code pending}: it needs a pending new golden there. */
    private record GoldenWriter(String name, List<String> args, boolean pending) {
    }

    private static List<GoldenWriter> goldenWriters() {
        return List.of(new GoldenWriter("golden update", List.of("golden", "update", "--only", "level1-crash"), false),
                new GoldenWriter("golden accept", List.of("golden", "accept", "--all"), true));
    }

    @BeforeAll
    static void inputFiles() throws IOException {
        WriterInputs made = WriterInputs.in(inputs);
        script = made.script();
        scene = made.scene();
        trace = made.trace();
        formatOne = inputs.resolve("format1.mcap");
        CliRun.runOk(new String[] {"sim", scene.toString(), "--updates", "20", "--format-version", "1", "--out",
                formatOne.toString()});
        json = made.conformanceJson();
    }

    @AfterAll
    static void unmount() throws Exception {
        if (tmpfs != null) {
            command("umount", tmpfs.toString());
        }
    }


    private static List<Writer> writers() {
        return List.of(
                new Writer("record", out -> List.of("record", "--level", "1", "--input", script.toString(), "--out",
                        out.toString())),
                new Writer("sim", out -> List.of("sim", scene.toString(), "--updates", "20", "-o", out.toString())),
                new Writer("render", out -> List.of("render", trace.toString(), "--update", "5", "-o", out.toString())),
                new Writer("diff --plot", out -> List.of("diff", trace.toString(), trace.toString(), "--plot",
                        out.toString())),
                new Writer("mcap recover", out -> List.of("mcap", "recover", trace.toString(), out.toString())),
                new Writer("mcap conformance write", out -> List.of("mcap", "conformance", "write", json.toString(),
                        "-o", out.toString())),
                new Writer("trace upgrade", out -> List.of("trace", "upgrade", formatOne.toString(), out.toString())),
                new Writer("replay --junit", out -> List.of("replay", trace.toString(), "--junit", out.toString())),
                new Writer("bench accuracy --out-dir", out -> List.of("bench", "accuracy", "--quick", "--out-dir",
                        out.toString())));
    }

    @TestFactory
    Stream<DynamicTest> onASimulatedFullDiskEveryWriterFailsCleanly() throws IOException {
        Path root = Files.createDirectory(scratch.resolve("simulated"));
        return writers().stream().map(w -> DynamicTest.dynamicTest(w.name(), () -> {
            Path dir = Files.createDirectory(root.resolve(w.name().replace(' ', '-')));
            assertFailsCleanly(w, dir, List.of("-D" + Main.FULL_DISK_PROPERTY + "=100"));
        }));
    }

    @TestFactory
    Stream<DynamicTest> onASimulatedFullDiskTheGoldenWritersLeaveTheRepositoryAsItWas() throws IOException {
        Path root = Files.createDirectory(scratch.resolve("simulated-golden"));
        return goldenWriters().stream().map(w -> DynamicTest.dynamicTest(w.name(), () -> {
            Path repo = goldenRepo(Files.createDirectory(root.resolve(w.name().replace(' ', '-'))), w);
            assertGoldenFailsCleanly(w, repo, List.of("-D" + Main.FULL_DISK_PROPERTY + "=100"));
        }));
    }

    @TestFactory
    Stream<DynamicTest> onAFullTmpfsEveryWriterFailsCleanly() throws Exception {
        Path disk = Files.createDirectory(scratch.resolve("tmpfs"));
        // Room for the golden writers' repositories (a golden and a pending recording of about 100 kB each).
        String refused = command("mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", disk.toString());
        assumeTrue(refused == null, "cannot mount a small tmpfs here (" + refused + "); the simulated full disk"
                + " covers the same commands");
        tmpfs = disk;
        List<Writer> all = writers();
        for (Writer w : all) {
            Files.createDirectory(disk.resolve(w.name().replace(' ', '-')));
        }
        Map<GoldenWriter, Path> repos = new java.util.LinkedHashMap<>();
        for (GoldenWriter w : goldenWriters()) {
            repos.put(w, goldenRepo(Files.createDirectory(disk.resolve(w.name().replace(' ', '-'))), w));
        }
        fill(disk);
        return Stream.concat(all.stream().map(w -> DynamicTest.dynamicTest(w.name(),
                () -> assertFailsCleanly(w, disk.resolve(w.name().replace(' ', '-')), List.of()))),
                repos.entrySet().stream().map(e -> DynamicTest.dynamicTest(e.getKey().name(),
                        () -> assertGoldenFailsCleanly(e.getKey(), e.getValue(), List.of()))));
    }

    /** A repository in {@code dir} with the golden level1-crash and, when {@code w} needs one, a pending new golden. */
    private static Path goldenRepo(Path dir, GoldenWriter w) throws IOException {
        Path root = dir.resolve("repo");
        GoldenFixtures.copy(root, "level1-crash");
        if (w.pending()) {
            CliRun.runOk(new String[] {"golden", "add", "level1-again", "--level", "1", "--input",
                    root.resolve("fixtures/inputs/level1-crash.txt").toString(), "--root", root.toString(), "--no-ci"});
        }
        return root;
    }

    private static void assertGoldenFailsCleanly(GoldenWriter w, Path root, List<String> jvmOptions) throws Exception {
        Map<String, String> before = contents(root);
        List<String> args = new ArrayList<>(w.args());
        args.addAll(List.of("--root", root.toString(), "--no-ci"));
        Child r = runChild(jvmOptions, args);
        assertEquals(ExitCode.BAD_INPUT, r.code(), w.name() + ": " + r.err());
        List<String> lines = r.err().strip().lines().toList();
        assertEquals(1, lines.size(), w.name() + ": one line: " + r.err());
        String line = lines.get(0);
        assertTrue(line.startsWith("spacetow: ") && line.contains("golden") && line.contains("No space left on device"),
                w.name() + ": names golden/ and the reason: " + line);
        assertEquals(before, contents(root), w.name() + ": every file of the repository as it was, nothing added");
    }

    /** Every file under {@code root} (relative path, forward slashes) with a digest of its bytes. */
    private static Map<String, String> contents(Path root) throws Exception {
        Map<String, String> files = new TreeMap<>();
        MessageDigest sha = MessageDigest.getInstance("SHA-256");
        try (Stream<Path> all = Files.walk(root)) {
            for (Path file : all.filter(Files::isRegularFile).toList()) {
                files.put(root.relativize(file).toString().replace('\\', '/'),
                        HexFormat.of().formatHex(sha.digest(Files.readAllBytes(file))));
            }
        }
        return files;
    }

    /** Writes to {@code disk} until it has no room left (a tmpfs counts pages, so small files fail too). */
    private static void fill(Path disk) throws IOException {
        byte[] block = new byte[4096];
        try (var filler = Files.newOutputStream(disk.resolve("filler"))) {
            while (true) {
                filler.write(block);
                filler.flush();
            }
        } catch (IOException e) {
            assertTrue(String.valueOf(e.getMessage()).contains("No space left"), "filled: " + e);
        }
    }

    private static void assertFailsCleanly(Writer w, Path dir, List<String> jvmOptions) throws Exception {
        Path out = dir.resolve(w.name().startsWith("bench") ? "study" : "out.file");
        Child r = runChild(jvmOptions, w.args().apply(out));
        assertEquals(ExitCode.BAD_INPUT, r.code(), w.name() + ": " + r.err());
        // bench accuracy reports each scene it measured before it writes; the error is the one line after.
        List<String> lines = r.err().strip().lines().toList();
        String line = lines.get(lines.size() - 1);
        assertEquals(1, lines.stream().filter(l -> l.startsWith("spacetow: ")).count(), w.name() + ": one line: " + r.err());
        assertTrue(line.startsWith("spacetow: ") && line.contains(out.getFileName().toString())
                && line.endsWith("No space left on device"), w.name() + ": names the output and the reason: " + line);
        assertTrue(!line.contains(inputs.toString()), w.name() + ": does not blame an input: " + line);
        try (Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(), left.toList(), w.name() + ": nothing at the output, no temporary or lock file");
        }
    }

    private record Child(int code, String err) {
    }

    private static Child runChild(List<String> jvmOptions, List<String> args) throws Exception {
        List<String> command = new ArrayList<>();
        command.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        command.addAll(jvmOptions);
        command.add("-Dspacetow.repo.root=" + WriterInputs.repo("").toAbsolutePath().normalize());
        command.addAll(List.of("-cp", System.getProperty("java.class.path"), "spacetow.cli.Main"));
        command.addAll(args);
        Path err = Files.createTempFile(inputs, "child", ".err");
        Process child = new ProcessBuilder(command).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(err.toFile()).start();
        assertTrue(child.waitFor(120, TimeUnit.SECONDS), "finished: " + args);
        return new Child(child.exitValue(), Files.readString(err, StandardCharsets.UTF_8));
    }

    /** Runs a system command; null when it succeeded, else what it printed. */
    private static String command(String... args) throws Exception {
        try {
            Process p = new ProcessBuilder(args).redirectErrorStream(true).start();
            String said = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).strip();
            return p.waitFor() == 0 ? null : said.isEmpty() ? "exit " + p.exitValue() : said;
        } catch (IOException e) {
            return e.getMessage();
        }
    }
}
