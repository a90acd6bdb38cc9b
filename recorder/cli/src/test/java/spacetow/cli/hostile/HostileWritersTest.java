package spacetow.cli.hostile;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import spacetow.cli.CliRun;
import spacetow.cli.ExitCode;
import spacetow.cli.WriterInputs;
import spacetow.files.OutputRefusedException;
import spacetow.golden.GoldenFixtures;
import spacetow.trace.LiveRecording;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Runs;

/**
 * Every writing command against every hostile output of the corpus ({@link HostileTarget}) that
 * applies to it, and against its own inputs. A refusal is exit 2 and one line naming the output and
 * what was expected, with the output's folder, the sentinel file, the special node and the inputs
 * exactly as they were (nothing half-written, no temporary or lock file left). Links planted at
 * the predictable temporary names are left alone while the command writes its output. The outputs
 * held by another process are held by one child JVM for the whole class.
 */
class HostileWritersTest {
    /** How a command names what it writes. */
    private enum Kind {
        /** A file it replaces only with --force (its argument is the file). */
        FILE,
        /** A report file it replaces whenever it runs (--junit). */
        REPORT,
        /** {@code DIR/index.html} of a report folder (--html; its argument is the folder). */
        INDEX,
        /** A folder it locks as a whole (golden/, --out-dir; its argument is the folder). */
        LOCKED_DIR
    }

    /** One writing command: its arguments for an output (see {@link Kind}), its inputs. */
    private record Writer(String name, Kind kind, String fileName, Function<Path, List<String>> args, List<Path> inputs,
            boolean headless) {
        List<String> argsFor(Path out, boolean force) {
            List<String> all = new ArrayList<>(args.apply(out));
            if (force) {
                all.add("--force");
            }
            return all;
        }

        String slug() {
            return name.replaceAll("[^a-z0-9]+", "-");
        }

        boolean applies(HostileTarget target) {
            return switch (kind) {
                case FILE, REPORT -> true;
                case INDEX -> !target.isSystemNode();
                // A folder's report files are claimed before the work too: one that is a FIFO is refused then.
                case LOCKED_DIR -> target == HostileTarget.HELD || target == HostileTarget.PLANTED_LOCK
                        || target == HostileTarget.FIFO && !fileName.isEmpty();
            };
        }

        boolean isGolden() {
            return name.startsWith("golden ") && kind == Kind.LOCKED_DIR;
        }
    }

    @TempDir
    static Path inputs;

    @TempDir
    static Path dir;

    private static Path script;
    private static Path scene;
    private static Path trace;
    private static Path copy;
    private static Path conformanceJson;
    private static Path level;
    private static Path heldRepo;
    private static Path plantedRepo;
    private static Path verifyRepo;
    private static Process holder;

    @BeforeAll
    static void inputsAndHolder() throws Exception {
        WriterInputs made = WriterInputs.in(inputs);
        script = made.script();
        scene = made.scene();
        trace = made.trace();
        conformanceJson = made.conformanceJson();
        copy = Files.copy(trace, inputs.resolve("copy.mcap"));
        level = Files.copy(WriterInputs.repo("game/src/main/resources/spacetow/levels/level1.json"),
                inputs.resolve("level.json"));
        heldRepo = goldenRepo("held");
        plantedRepo = goldenRepo("planted");
        verifyRepo = goldenRepo("verify");
        HostileTarget.PLANTED_LOCK.plant(plantedRepo.resolve("golden"), "");
        holder = hold();
    }

    @AfterAll
    static void release() throws Exception {
        if (holder != null) {
            holder.getOutputStream().close();
            assertTrue(holder.waitFor(60, TimeUnit.SECONDS), "the holder let go");
        }
    }

    private static Path goldenRepo(String name) throws IOException {
        Path root = dir.resolve("repo-" + name);
        GoldenFixtures.copy(root, "level1-crash");
        Files.copy(script, root.resolve("fixtures/inputs/short.txt"));
        return root;
    }

    private static List<Writer> writers() {
        List<Writer> all = new ArrayList<>(List.of(
                file("record", "out.mcap", out -> List.of("record", "--level", "1", "--input", script.toString(), "--out",
                        out.toString()), script),
                file("sim", "out.mcap", out -> List.of("sim", scene.toString(), "--updates", "20", "-o", out.toString()),
                        scene),
                file("render", "out.png", out -> List.of("render", trace.toString(), "--update", "5", "-o",
                        out.toString()), trace),
                file("diff --plot", "out.png", out -> List.of("diff", trace.toString(), copy.toString(), "--plot",
                        out.toString()), trace),
                file("mcap recover", "out.mcap", out -> List.of("mcap", "recover", trace.toString(), out.toString()), trace),
                file("trace upgrade", "out.mcap", out -> List.of("trace", "upgrade", trace.toString(), out.toString()),
                        trace),
                new Writer("mcap conformance write", Kind.FILE, "out.mcap", out -> List.of("mcap", "conformance", "write",
                        conformanceJson.toString(), "-o", out.toString()), List.of(conformanceJson), true),
                new Writer("play --record", Kind.FILE, "out.mcap", out -> List.of("play", "--level-file", level.toString(),
                        "--record", out.toString()), List.of(level), false),
                report("replay --junit", out -> List.of("replay", trace.toString(), "--junit", out.toString()), trace),
                report("verify --junit", out -> List.of("verify", trace.toString(), "--junit", out.toString()), trace),
                new Writer("golden verify --junit", Kind.REPORT, "out.xml", out -> golden(verifyRepo, "verify",
                        "--only", "level1-crash", "--junit", out.toString()), List.of(), true),
                new Writer("diff --html", Kind.INDEX, "index.html", folder -> List.of("diff", trace.toString(),
                        copy.toString(), "--html", folder.toString()), List.of(), true),
                new Writer("golden verify --html", Kind.INDEX, "index.html", folder -> golden(verifyRepo, "verify",
                        "--only", "level1-crash", "--html", folder.toString()), List.of(), true),
                new Writer("bench accuracy --out-dir", Kind.LOCKED_DIR, "results.csv", folder -> List.of("bench",
                        "accuracy", "--quick", "--out-dir", folder.toString()), List.of(), true),
                new Writer("bench frontier --out-dir", Kind.LOCKED_DIR, "frontier.csv", folder -> List.of("bench",
                        "frontier", "cave", "--quick", "--out-dir", folder.toString()), List.of(), true)));
        for (String[] command : new String[][] {{"update", "--only", "level1-crash"}, {"accept", "--all"},
                {"reject", "--all"}, {"review"}, {"add", "level1-added", "--level", "1", "--input", "SCRIPT"}}) {
            all.add(locked("golden " + command[0], folder -> golden(folder.getParent(), command)));
        }
        return all;
    }

    private static Writer file(String name, String fileName, Function<Path, List<String>> args, Path input) {
        return new Writer(name, Kind.FILE, fileName, args, List.of(input), true);
    }

    private static Writer report(String name, Function<Path, List<String>> args, Path input) {
        return new Writer(name, Kind.REPORT, "out.xml", args, List.of(input), true);
    }

    private static Writer locked(String name, Function<Path, List<String>> args) {
        return new Writer(name, Kind.LOCKED_DIR, "", args, List.of(), true);
    }

    /** {@code golden COMMAND...} against the repository {@code root}, outside CI. */
    private static List<String> golden(Path root, String... command) {
        List<String> args = new ArrayList<>(List.of("golden"));
        for (String word : command) {
            args.add(word.equals("SCRIPT") ? root.resolve("fixtures/inputs/short.txt").toString() : word);
        }
        args.addAll(List.of("--root", root.toString(), "--no-ci"));
        return args;
    }

    /** The folder a case runs in: for golden commands the repository's golden/, else a folder of its own. */
    private static Path folderOf(Writer w, HostileTarget target) {
        if (w.isGolden()) {
            return (target == HostileTarget.HELD ? heldRepo : plantedRepo).resolve("golden");
        }
        return dir.resolve(w.slug()).resolve(target.name().toLowerCase(Locale.ROOT));
    }

    /** The name {@code target} is planted at: a locked folder's lock is the folder's own (an empty name). */
    private static String plantedName(Writer w, HostileTarget target) {
        return w.kind() == Kind.LOCKED_DIR && target != HostileTarget.FIFO ? "" : w.fileName();
    }

    /** What {@code w} is given as its output in {@code folder}: the file, or the folder itself. */
    private static Path argument(Writer w, Path folder, Path out) {
        return w.kind() == Kind.FILE || w.kind() == Kind.REPORT ? out : folder;
    }

    /** Starts the child JVM that holds the output of every {@link HostileTarget#HELD} case, once it holds them all. */
    private static Process hold() throws Exception {
        Set<String> held = new LinkedHashSet<>();
        for (Writer w : writers()) {
            Path folder = Files.createDirectories(folderOf(w, HostileTarget.HELD));
            held.add(w.kind() == Kind.LOCKED_DIR ? folder.toString() : folder.resolve(w.fileName()).toString());
        }
        held.add(Files.createDirectories(liveHeld().getParent()).resolve(liveHeld().getFileName()).toString());
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), HostileCorpus.class.getName(), "hold"));
        command.addAll(held);
        Process p = new ProcessBuilder(command).redirectError(ProcessBuilder.Redirect.INHERIT).start();
        String line = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8)).readLine();
        assertEquals("held", line, "the holder took every output");
        return p;
    }

    @TestFactory
    Stream<DynamicTest> everyWriterAgainstEveryHostileOutput() {
        List<DynamicTest> tests = new ArrayList<>();
        for (Writer w : writers()) {
            for (HostileTarget target : HostileTarget.values()) {
                if (w.applies(target)) {
                    tests.add(DynamicTest.dynamicTest(w.name() + " onto " + target, () -> onto(w, target)));
                }
            }
        }
        return tests.stream();
    }

    private static void onto(Writer w, HostileTarget target) throws Exception {
        assumeTrue(w.headless() || target.refusal() != null, "writing needs a display");
        Path folder = Files.createDirectories(folderOf(w, target));
        Path out = target == HostileTarget.HELD ? folder.resolve(w.fileName())
                : w.isGolden() ? folder : target.plant(folder, plantedName(w, target));
        assumeTrue(out != null, target + " cannot be made on this machine");
        Map<String, String> before = snapshot(folder);
        Map<String, String> inputsBefore = snapshot(inputs);
        // Only what would be replaced with --force is tried with it (golden/ and the reports have none).
        boolean force = (w.kind() == Kind.FILE || w.kind() == Kind.LOCKED_DIR && !w.fileName().isEmpty())
                && target.forced();
        CliRun r = CliRun.run(w.argsFor(argument(w, folder, out), force).toArray(String[]::new));
        String what = w.name() + " onto " + target + ": " + r.out() + r.err();
        if (target.refusal() == null) {
            assertWroteBesidePlantedLinks(what, r, folder, out, before);
        } else {
            assertEquals(ExitCode.BAD_INPUT, r.code(), what);
            assertEquals(1, r.err().strip().lines().count(), "one line: " + what);
            assertTrue(r.err().contains(refusal(w, target)), "expected '" + refusal(w, target) + "': " + what);
            String named = w.isGolden() ? "golden/" : w.kind() == Kind.LOCKED_DIR && target != HostileTarget.FIFO
                    ? folder.toString() : out.toString();
            assertTrue(r.err().contains(named), "names " + named + ": " + what);
            assertEquals(before, snapshot(folder), "the output's folder is as it was: " + what);
        }
        assertEquals(inputsBefore, snapshot(inputs), "the inputs are as they were: " + what);
        assertUntouched(target, folder, out, what);
    }

    /** The sentinel is as it was, and the special node is still that node. */
    private static void assertUntouched(HostileTarget target, Path folder, Path out, String what) throws IOException {
        Path sentinel = folder.resolve(HostileTarget.SENTINEL);
        if (Files.exists(sentinel)) {
            assertEquals(HostileTarget.SENTINEL_TEXT, Files.readString(sentinel), "the sentinel: " + what);
        }
        switch (target) {
            case FIFO -> assertTrue(HostileTarget.isFifo(out), "still a FIFO: " + what);
            case DEVICE, DEV_NULL, DEV_FULL -> assertTrue(HostileTarget.isCharacterDevice(out),
                    out + " is still a character device: " + what);
            case LINK_TO_SENTINEL, DANGLING_LINK -> assertTrue(Files.isSymbolicLink(out), "still a link: " + what);
            default -> {
            }
        }
        assertFalse(Files.exists(folder.resolve("created-through-the-link"), LinkOption.NOFOLLOW_LINKS),
                "nothing made through a dangling link: " + what);
    }

    /** The one line a refusal of {@code target} says, for a command of {@code w}'s kind. */
    private static String refusal(Writer w, HostileTarget target) {
        if (target == HostileTarget.HELD) {
            return target.refusal() + holder.pid() + "); try again when it has finished";
        }
        boolean link = target == HostileTarget.LINK_TO_SENTINEL || target == HostileTarget.DANGLING_LINK;
        if (link && w.kind() != Kind.FILE) {
            // A report is replaced without --force, so a link at its name is refused rather than followed.
            return "is a symbolic link; a report replaces its file whole and is never written through a link";
        }
        return target.refusal();
    }

    /** The output was written as a regular file; every planted link is still a link to the sentinel; nothing else was added. */
    private static void assertWroteBesidePlantedLinks(String what, CliRun r, Path folder, Path out,
            Map<String, String> before) throws IOException {
        assertEquals(ExitCode.OK, r.code(), what);
        assertTrue(Files.isRegularFile(out, LinkOption.NOFOLLOW_LINKS), "wrote " + out + ": " + what);
        if (out.toString().endsWith(".xml")) {
            assertTrue(Files.readString(out).startsWith("<?xml"), "a whole report: " + what);
        }
        Map<String, String> after = snapshot(folder);
        after.remove(folder.relativize(out).toString());
        assertEquals(before, after, "the planted links are left alone and nothing else is added: " + what);
    }

    /** The file of a window's live recording that the holder process holds. */
    private static Path liveHeld() {
        return dir.resolve("live-recording").resolve("held").resolve("attempt-2.mcap");
    }

    /**
     * A recording made while a game is played (each attempt of {@code play --record}, and F5)
     * claims its file as the commands do: one another process writes is refused with the same
     * line, and nothing is made beside it.
     */
    @Test
    void aLiveRecordingIsRefusedAFileAnotherProcessWrites() throws Exception {
        Path out = liveHeld();
        Map<String, String> before = snapshot(out.getParent());
        OutputRefusedException e = assertThrows(OutputRefusedException.class, () -> LiveRecording.start(
                Runs.level(1, "keyboard", "", Map.of(), 0), RecordingOptions.defaults(), out));
        assertEquals(out + " is in use by another process (pid " + holder.pid() + "); try again when it has finished",
                e.getMessage());
        assertEquals(before, snapshot(out.getParent()));
    }

    @TestFactory
    Stream<DynamicTest> anOutputThatIsAnInputIsRefusedUnderAnyName() {
        return writers().stream().filter(w -> !w.inputs().isEmpty()).map(w -> DynamicTest.dynamicTest(w.name()
                + " onto its input", () -> {
                    Path folder = Files.createDirectories(dir.resolve(w.slug()).resolve("input"));
                    Path input = w.inputs().get(0);
                    Path dotted = input.getParent().resolve(".").resolve(input.getFileName());
                    Path link = Files.createSymbolicLink(folder.resolve("link-to-input"), input);
                    for (Path name : List.of(input, dotted, link)) {
                        Map<String, String> before = snapshot(inputs);
                        CliRun r = CliRun.run(w.argsFor(name, w.kind() == Kind.FILE).toArray(String[]::new));
                        String what = w.name() + " onto " + name + ": " + r.err();
                        assertEquals(ExitCode.BAD_INPUT, r.code(), what);
                        assertEquals(1, r.err().strip().lines().count(), what);
                        // A report is never written through a link, whatever it leads to.
                        String expected = name == link && w.kind() != Kind.FILE ? " is a symbolic link; a report"
                                : " is also an input (";
                        assertTrue(r.err().contains(name + expected), what);
                        assertEquals(before, snapshot(inputs), what);
                    }
                }));
    }

    /** Every entry under {@code root} (links as their target, files by size and hash, special files by type). */
    private static Map<String, String> snapshot(Path root) throws IOException {
        Map<String, String> files = new TreeMap<>();
        try (Stream<Path> all = Files.walk(root)) {
            for (Path p : all.sorted().toList()) {
                String key = root.relativize(p).toString();
                if (Files.isSymbolicLink(p)) {
                    files.put(key, "-> " + Files.readSymbolicLink(p));
                } else if (Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                    byte[] bytes = Files.readAllBytes(p);
                    files.put(key, bytes.length + " bytes, hash " + Arrays.hashCode(bytes));
                } else if (Files.isDirectory(p, LinkOption.NOFOLLOW_LINKS)) {
                    files.put(key, "folder");
                } else {
                    files.put(key, HostileTarget.isFifo(p) ? "fifo" : HostileTarget.isCharacterDevice(p) ? "device"
                            : "special");
                }
            }
        }
        return files;
    }
}
