package spacetow.cli.mcap;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.cli.ExitCode;
import spacetow.cli.Main;
import spacetow.mcap.Compression;
import spacetow.mcap.McapTestFiles;
import spacetow.mcap.McapWriterOptions;
import spacetow.mcap.SampleFiles;

class McapCommandsTest {
    @TempDir
    Path dir;
    Path sample;

    /** Exit code and captured streams of one command line. */
    record Run(int code, String out, String err) {
        List<String> outLines() {
            return out.lines().collect(Collectors.toList());
        }
    }

    static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(new PrintWriter(out, true), new PrintWriter(err, true), args);
        return new Run(code, out.toString(), err.toString());
    }

    @BeforeEach
    void writeSample() throws IOException {
        sample = Files.write(dir.resolve("sample.mcap"),
                SampleFiles.write(McapWriterOptions.builder().chunkSize(2048).build(), 300));
    }

    private static void assertOneLineError(Run run, int code, String fragment) {
        assertEquals(code, run.code(), run.err());
        assertEquals(1, run.err().lines().count(), run.err());
        assertTrue(run.err().startsWith("spacetow: ") && run.err().contains(fragment), run.err());
    }

    @Test
    void infoShowsCountsTimesChunksAndChannelRates() {
        Run run = run("mcap", "info", sample.toString());
        assertEquals(ExitCode.OK, run.code(), run.err());
        assertTrue(run.out().contains("library:     spacetow-mcap"), run.out());
        assertTrue(run.out().contains("profile:     spacetow-test"), run.out());
        assertTrue(run.out().contains("messages:    300"), run.out());
        assertTrue(run.out().contains("duration:    0.299000000 s"), run.out());
        assertTrue(run.out().contains("start:       1.000000000 (1000000000 ns)"), run.out());
        assertTrue(run.out().contains("{zstd="), run.out());
        assertTrue(run.out().contains("(1) /state") && run.out().contains("100 msgs (334.45 Hz) : Pose [json]"), run.out());
        assertTrue(run.out().contains("(3) /raw") && run.out().contains("no schema [bytes]"), run.out());
    }

    @Test
    void infoCountsMessagesOfFilesWithoutStatistics() throws IOException {
        Path bare = Files.write(dir.resolve("bare.mcap"), SampleFiles.write(McapWriterOptions.builder().statistics(false)
                .indexes(false).summaryOffsets(false).build(), 30));
        Run run = run("mcap", "info", bare.toString());
        assertEquals(ExitCode.OK, run.code(), run.err());
        assertTrue(run.out().contains("messages:    30"), run.out());
    }

    @Test
    void missingOrInvalidFilesAreOneLineBadInput() throws IOException {
        assertOneLineError(run("mcap", "info", dir.resolve("nope.mcap").toString()), ExitCode.BAD_INPUT, "no such file");
        Path junk = Files.write(dir.resolve("junk.mcap"), new byte[200]);
        assertOneLineError(run("mcap", "info", junk.toString()), ExitCode.BAD_INPUT, "not a valid MCAP file: bad opening magic");
        assertOneLineError(run("mcap", "cat", junk.toString()), ExitCode.BAD_INPUT, "not a valid MCAP file");
        assertOneLineError(run("mcap", "doctor", dir.toString()), ExitCode.BAD_INPUT, "not a regular file");
    }

    @Test
    void doctorAcceptsAGoodFileAndListsEveryProblemOfABadOne() throws IOException {
        Run ok = run("mcap", "doctor", sample.toString());
        assertEquals(ExitCode.OK, ok.code(), ok.out());
        assertTrue(ok.out().contains(": ok ("), ok.out());
        byte[] bytes = Files.readAllBytes(sample);
        bytes[bytes.length - 30] ^= 1; // inside the Footer: summary_crc no longer matches
        Path bad = Files.write(dir.resolve("bad.mcap"), bytes);
        Run run = run("mcap", "doctor", bad.toString());
        assertEquals(ExitCode.BAD_INPUT, run.code());
        assertTrue(run.out().contains("Footer"), run.out());
        assertTrue(run.err().contains("problem"), run.err());
    }

    @Test
    void catPrintsEveryMessageInTimeOrderAndFilters() {
        Run all = run("mcap", "cat", sample.toString());
        assertEquals(ExitCode.OK, all.code(), all.err());
        assertEquals(300, all.outLines().size());
        assertEquals("1000000000 /state [Pose] [123 34 115 116 101 112 34 58 48 44...]", all.outLines().get(0));
        Run some = run("mcap", "cat", sample.toString(), "--topics", "/events,/raw", "--start", "1.01s",
                "--end", "1020ms");
        assertEquals(ExitCode.OK, some.code(), some.err());
        assertEquals(7, some.outLines().size(), some.out());
        assertTrue(some.outLines().stream().noneMatch(l -> l.contains("/state")));
        assertEquals("1010000000 /events [Event] [123 34 115 116 101 112 34 58 49 48...]", some.outLines().get(0));
    }

    @Test
    void catStillTakesBareNanosecondsWithANotice() {
        Run old = run("mcap", "cat", sample.toString(), "--start", "1010000000", "--end", "1020000000");
        Run units = run("mcap", "cat", sample.toString(), "--start", "1.01s", "--end", "1020ms");
        assertEquals(ExitCode.OK, old.code(), old.err());
        assertEquals(units.out(), old.out());
        assertEquals(2, old.err().lines().filter(l -> l.startsWith("spacetow: note: --")
                && l.contains("(a time without a unit) is deprecated")).count(), old.err());
    }

    @Test
    void catJsonGivesOneObjectPerLine() throws IOException {
        Run run = run("mcap", "cat", sample.toString(), "--json", "--topics", "/state,/raw", "--end", "1000000002ns");
        assertEquals(ExitCode.OK, run.code(), run.err());
        JsonNode first = new ObjectMapper().readTree(run.outLines().get(0));
        assertEquals("/state", first.get("topic").asText());
        assertEquals("1000000000", first.get("log_time").asText());
        assertEquals(0, first.get("data").get("step").asInt());
        assertEquals(1, run.outLines().size());
    }

    @Test
    void catRejectsBadOptionsInOneLine() {
        assertOneLineError(run("mcap", "cat", sample.toString(), "--start", "soon"), ExitCode.BAD_INPUT,
                "--start must be a time with a unit (1.5s, 250ms, 1500us, 40ns) but was 'soon'");
        assertOneLineError(run("mcap", "cat", sample.toString(), "--start", "5us", "--end", "4000ns"),
                ExitCode.BAD_INPUT, "must not be after --end");
        assertOneLineError(run("mcap", "cat", sample.toString(), "--topics", "/nope"), ExitCode.BAD_INPUT,
                "no channel with topic /nope");
    }

    @Test
    void recoverExitCodesFollowWhatWasLost() throws IOException {
        Path out = dir.resolve("out.mcap");
        Run lossless = run("mcap", "recover", sample.toString(), out.toString());
        assertEquals(ExitCode.OK, lossless.code(), lossless.out() + lossless.err());
        assertTrue(lossless.out().contains("recovered: 300 messages, 3 channels, 2 schemas, 1 attachments, 1 metadata"),
                lossless.out());
        assertEquals(ExitCode.OK, run("mcap", "doctor", out.toString()).code());

        byte[] bytes = Files.readAllBytes(sample);
        Path cut = Files.write(dir.resolve("cut.mcap"), Arrays.copyOf(bytes, bytes.length * 2 / 3));
        Path cutOut = dir.resolve("cut-recovered.mcap");
        Run lossy = run("mcap", "recover", cut.toString(), cutOut.toString(), "--compression", "lz4");
        assertEquals(ExitCode.DIVERGED, lossy.code(), lossy.out());
        assertTrue(lossy.out().contains("lost: "), lossy.out());
        assertEquals(ExitCode.OK, run("mcap", "doctor", cutOut.toString()).code());

        Path junk = Files.write(dir.resolve("junk.bin"), new byte[100]);
        Path junkOut = dir.resolve("junk-recovered.mcap");
        Run nothing = run("mcap", "recover", junk.toString(), junkOut.toString());
        assertEquals(ExitCode.BAD_INPUT, nothing.code());
        assertTrue(nothing.err().contains("nothing recovered"), nothing.err());
        assertFalse(Files.exists(junkOut));
        try (Stream<Path> files = Files.list(dir)) {
            assertTrue(files.noneMatch(p -> p.toString().endsWith(".partial") || p.toString().endsWith(".lock")),
                    "no temporary files left behind");
        }
        assertOneLineError(run("mcap", "recover", sample.toString(), out.toString(), "--compression", "gzip"),
                ExitCode.BAD_INPUT, "--compression must be zstd, lz4 or none but was gzip");
    }

    @Test
    void conformanceReadAndWriteMatchTheCorpus() throws IOException {
        Path json = McapTestFiles.corpus().resolve("OneMessage/OneMessage-ch-chx-mx-rch-rsh-st-sum.json");
        Path mcap = McapTestFiles.mcapFor(json);
        Run read = run("mcap", "conformance", "read", mcap.toString());
        assertEquals(ExitCode.OK, read.code(), read.err());
        ObjectMapper mapper = new ObjectMapper();
        assertEquals(mapper.readTree(json.toFile()).get("records"), mapper.readTree(read.out()).get("records"));

        Path written = dir.resolve("written.mcap");
        assertEquals(ExitCode.OK, run("mcap", "conformance", "write", json.toString(), "--output", written.toString()).code());
        assertArrayEquals(Files.readAllBytes(mcap), Files.readAllBytes(written));

        PrintStream stdout = System.out;
        ByteArrayOutputStream captured = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(captured, true));
            assertEquals(ExitCode.OK, run("mcap", "conformance", "write", json.toString()).code());
        } finally {
            System.setOut(stdout);
        }
        assertArrayEquals(Files.readAllBytes(mcap), captured.toByteArray());

        Path broken = Files.writeString(dir.resolve("broken.json"), "{\"records\": [");
        assertOneLineError(run("mcap", "conformance", "write", broken.toString()), ExitCode.BAD_INPUT, "not valid JSON");
    }

    @Test
    void benchPrintsThroughputForEveryCompression() {
        Run run = run("mcap", "bench", "--megabytes", "1", "--runs", "1");
        assertEquals(ExitCode.OK, run.code(), run.err());
        for (Compression c : Compression.values()) {
            String name = c == Compression.NONE ? "none" : c.wireName();
            assertTrue(run.outLines().stream().anyMatch(l -> l.startsWith(name + " ")), run.out());
        }
        assertOneLineError(run("mcap", "bench", "--megabytes", "0"), ExitCode.BAD_INPUT, "--megabytes must be in 1..1024");
    }
}
