package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.Channel;
import spacetow.mcap.Header;
import spacetow.mcap.McapWriter;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.Message;
import spacetow.mcap.Metadata;
import spacetow.trace.McapRecordCopy;

/**
 * Every row of docs/errors.md, run as written: the command exits with the row's code, prints the
 * row's message as its only line on standard error, and leaves the directory of input files
 * exactly as it was (no output, partial or temporary file behind). The table is the test's data,
 * so the document cannot drift from what users see.
 */
class ErrorCatalogTest {
    private static final Pattern ROW = Pattern.compile("^\\| *(\\d+) *\\|(.*)\\| *`([^`]*)` *\\| *`(.*)` *\\| *(\\d) *\\|$");

    @TempDir
    static Path dir;

    private record Case(int number, String input, String command, String message, int exit) {
    }

    @BeforeAll
    static void inputFiles() throws IOException {
        Files.createDirectory(dir.resolve("a-directory"));
        Files.createDirectory(dir.resolve("out"));
        Files.createSymbolicLink(dir.resolve("link.xml"), dir.resolve("not-mcap.mcap"));
        Files.write(dir.resolve("latin1.txt"), new byte[] {'1', '0', ' ', 'n', 'o', 'n', (byte) 0xE9, '\n'});
        Files.writeString(dir.resolve("empty.txt"), "# no segments\n");
        Files.writeString(dir.resolve("jump.txt"), "10 none\n5 jump\n");
        Files.writeString(dir.resolve("negative.txt"), "-5 none\n");
        Files.writeString(dir.resolve("huge.txt"), "10000001 none\n");
        Files.writeString(dir.resolve("twice.txt"), "3 left+left\n");
        Files.writeString(dir.resolve("mixed.txt"), "3 none+up\n");
        Files.writeString(dir.resolve("extra.txt"), "3 up left\n");
        Files.writeString(dir.resolve("nocontrols.txt"), "12\n");
        Files.writeString(dir.resolve("ok.txt"), "5 none\n");
        String pendulum = Files.readString(repo("fixtures/scenes/pendulum.json"));
        String drop = Files.readString(repo("fixtures/scenes/tune-drop.json"));
        Files.writeString(dir.resolve("accuracy.json"), drop.replace("\"position\": 0.05", "\"position\": -0.05"));
        Files.writeString(dir.resolve("accuracy-key.json"), drop.replace("\"position\": 0.05 }",
                "\"position\": 0.05, \"energie\": 1 }"));
        Files.writeString(dir.resolve("syntax.json"), pendulum.substring(0, 200));
        Files.writeString(dir.resolve("radius.json"), pendulum.replace("\"radius\": 0.25", "\"radius\": -0.5"));
        Files.writeString(dir.resolve("kind.json"), pendulum.replace("\"kind\": \"circle\", \"radius\": 0.25",
                "\"kind\": \"blob\", \"radius\": 0.25"));
        Files.writeString(dir.resolve("format.json"), pendulum.replace("crappy-scene", "other-scene"));
        Files.writeString(dir.resolve("sleep.json"), pendulum.replace("\"substeps\": 2 }",
                "\"substeps\": 2, \"sleep\": { \"timeToSleep\": 0 } }"));
        Files.writeString(dir.resolve("not-mcap.mcap"), "hello, not an MCAP file\n");
        Path good = dir.resolve("good.mcap");
        assertEquals(ExitCode.OK, run("sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "60",
                "--out", good.toString()).code());
        plainMcap(dir.resolve("plain.mcap"));
        // Cut from the plain file, whose bytes do not depend on the JDK (a trace's environment record does).
        byte[] bytes = Files.readAllBytes(dir.resolve("plain.mcap"));
        Files.write(dir.resolve("cut.mcap"), java.util.Arrays.copyOf(bytes, bytes.length - 20));
        rewriteMetadata(good, dir.resolve("v99.mcap"), "format_version", "99");
        goldenCheckouts();
    }

    /**
     * Checkouts for the golden commands' rows: {@code g-ok} with one listed golden (no trace, so
     * only commands that fail before reading it are run on it), and one checkout per kind of bad
     * manifest or pending file.
     */
    private static void goldenCheckouts() throws IOException {
        String manifest = """
                {
                  "version": 1,
                  "recording": {"stateEvery": 1, "keyframeEvery": 500, "compression": "zstd", "formatVersion": 2},
                  "entries": [
                    {"trace": "crash.mcap", "level": 1, "script": "fixtures/inputs/crash.txt", "config": {}, "seed": 1,
                     "covers": "a short run"}
                  ]
                }
                """;
        goldenCheckout("g-ok", manifest);
        goldenCheckout("g-badscript", manifest.replace("fixtures/inputs/crash.txt", "fixtures/inputs/missing.txt"));
        goldenCheckout("g-escape", manifest.replace("fixtures/inputs/crash.txt", "../outside.txt"));
        goldenCheckout("g-badmanifest", manifest.substring(0, 60));
        String root = "\"covers\": \"a short run\"}";
        goldenCheckout("g-orphan", manifest.replace(root, root + ",\n" + branch("drop", "gone")));
        goldenCheckout("g-cycle", manifest.replace(root, root + ",\n" + branch("b", "c") + ",\n" + branch("c", "b")));
        Path pending = goldenCheckout("g-badpending", manifest).resolve("golden").resolve(".pending");
        Files.createDirectory(pending);
        Files.writeString(pending.resolve("crash.mcap"), "not a trace\n");
    }

    /** A manifest entry for a branch {@code name} of {@code parent}. */
    private static String branch(String name, String parent) {
        return "    {\"trace\": \"" + name + ".mcap\", \"level\": 1, \"script\": \"fixtures/inputs/crash.txt\","
                + " \"branch\": {\"parent\": \"" + parent + "\", \"at\": 2}, \"covers\": \"a branch\"}";
    }

    private static Path goldenCheckout(String name, String manifest) throws IOException {
        Path root = dir.resolve(name);
        Files.createDirectories(root.resolve("golden"));
        Files.createDirectories(root.resolve("fixtures").resolve("inputs"));
        Files.writeString(root.resolve("fixtures").resolve("inputs").resolve("crash.txt"), "5 none\n");
        Files.writeString(root.resolve("golden").resolve("manifest.json"), manifest);
        return root;
    }

    private static Path repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve(relative).toAbsolutePath().normalize();
    }

    /** A valid MCAP file that is not a trace: no run metadata. */
    private static void plainMcap(Path file) throws IOException {
        try (OutputStream out = Files.newOutputStream(file); McapWriter writer = new McapWriter(out, McapWriterOptions.defaults())) {
            writer.writeHeader(new Header("other", "other-writer"));
            writer.writeChannel(new Channel(1, 0, "/raw", "bytes", Map.of()));
            writer.writeMessage(new Message(1, 0, 1, 1, new byte[] {1}));
        }
    }

    /** {@code in} copied to {@code out} with one run metadata value changed. */
    private static void rewriteMetadata(Path in, Path out, String key, String value) throws IOException {
        McapRecordCopy.copy(in, out, r -> {
            if (r instanceof Metadata m && m.name().equals("spacetow.run")) {
                Map<String, String> values = new TreeMap<>(m.metadata());
                values.put(key, value);
                return new Metadata(m.name(), values);
            }
            return r;
        });
    }

    static List<Case> cases() throws IOException {
        List<Case> cases = new ArrayList<>();
        for (String line : Files.readAllLines(repo("docs/errors.md"))) {
            Matcher m = ROW.matcher(line);
            if (m.matches()) {
                cases.add(new Case(Integer.parseInt(m.group(1)), m.group(2).trim(), m.group(3),
                        m.group(4).replace("\\|", "|"), Integer.parseInt(m.group(5))));
            }
        }
        return cases;
    }

    @Test
    void theTableHasAtLeastThirtyNumberedRows() throws IOException {
        List<Case> cases = cases();
        assertTrue(cases.size() >= 30, cases.size() + " rows");
        for (int i = 0; i < cases.size(); i++) {
            assertEquals(i + 1, cases.get(i).number(), "rows are numbered 1, 2, ...");
        }
    }

    @TestFactory
    Stream<DynamicTest> everyRowGivesItsMessageAndExitCodeAndLeavesNoFile() throws IOException {
        return cases().stream().map(c -> DynamicTest.dynamicTest(c.number() + ": " + c.input(), () -> check(c)));
    }

    private static void check(Case c) throws IOException {
        String base = dir.toString();
        String[] args = c.command().replace("DIR", base).replace("REPO", repo("").toString()).split(" +");
        assertEquals("spacetow", args[0]);
        List<String> before = listing();
        CliRun r = run(java.util.Arrays.copyOfRange(args, 1, args.length));
        String expected = c.message().replace("DIR", base).replace("REPO", repo("").toString());
        assertEquals(c.exit(), r.code(), r.err());
        assertEquals(expected + System.lineSeparator(), r.err(), "the one line on standard error");
        assertEquals(before, listing(), "no file is left behind");
    }

    private static List<String> listing() throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            return files.map(p -> dir.relativize(p).toString()).sorted().toList();
        }
    }
}
