package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;
import spacetow.golden.GoldenFixtures;
import spacetow.trace.DivergentTraces;

/** The --json shapes of verify, replay, info and golden verify (docs/golden.md, "JSON reports"), and --junit. */
class JsonReportsTest {
    static final List<String> REPLAY = List.of("schema", "file", "level", "updates", "status", "firstCompared",
            "resumedFrom", "updatesSimulated", "statesCompared", "divergence", "resumed");
    static final List<String> DIVERGENCE = List.of("update", "body", "field", "expected", "actual");
    static final List<String> INFO = List.of("schema", "file", "bytes", "kind", "level", "sourceFile", "sourceSha256",
            "updates", "seconds", "states", "stateEvery", "keyframes", "keyframeEvery", "events", "eventKinds", "config",
            "seed", "input", "inputSha256", "formatVersion", "engineVersion", "environment");
    static final List<String> GOLDEN_VERIFY = List.of("schema", "passed", "ci", "shard", "seconds", "goldens", "orphans",
            "unreviewed", "pending");
    static final List<String> GOLDEN = List.of("name", "label", "level", "status", "updates", "seconds", "summary",
            "fresh", "diff");

    @TempDir
    static Path dir;
    static Path golden;
    static Path divergent;

    @BeforeAll
    static void traces() throws IOException {
        golden = GoldenFixtures.repo().goldenDir().resolve("level1-crash.mcap");
        divergent = dir.resolve("divergent.mcap");
        DivergentTraces.pendulum(divergent, 40);
    }

    static JsonNode json(String text) throws IOException {
        return new ObjectMapper().readTree(text);
    }

    static List<String> keys(JsonNode node) {
        List<String> keys = new ArrayList<>();
        node.fieldNames().forEachRemaining(keys::add);
        return keys;
    }

    @Test
    void replayJsonNamesTheDivergenceOrNone() throws IOException {
        CliRun ok = run("replay", golden.toString(), "--json");
        assertEquals(ExitCode.OK, ok.code(), ok.err());
        JsonNode j = json(ok.out());
        assertEquals(REPLAY, keys(j));
        assertEquals("spacetow.replay/1", j.get("schema").asText());
        assertEquals("ok", j.get("status").asText());
        assertTrue(j.get("divergence").isNull());
        assertEquals(452, j.get("statesCompared").asLong());
        CliRun bad = run("replay", divergent.toString(), "--json");
        assertEquals(ExitCode.DIVERGED, bad.code());
        JsonNode d = json(bad.out()).get("divergence");
        assertEquals(DIVERGENCE, keys(d));
        assertEquals(1, d.get("update").asLong());
    }

    @Test
    void verifyJsonHasOneObjectPerTraceInTheGivenOrder() throws IOException {
        Path missing = dir.resolve("missing.mcap");
        CliRun r = run("verify", divergent.toString(), golden.toString(), missing.toString(), "--json");
        assertEquals(ExitCode.DIVERGED, r.code());
        JsonNode j = json(r.out());
        assertEquals(List.of("schema", "ok", "total", "traces"), keys(j));
        assertEquals("spacetow.verify/1", j.get("schema").asText());
        assertEquals(1, j.get("ok").asLong());
        assertEquals(3, j.get("total").asLong());
        assertEquals(REPLAY.subList(1, REPLAY.size() - 1), keys(j.get("traces").get(0)));
        assertEquals("diverged", j.get("traces").get(0).get("status").asText());
        assertEquals("ok", j.get("traces").get(1).get("status").asText());
        assertEquals(List.of("file", "status", "error"), keys(j.get("traces").get(2)));
        assertEquals("unreadable", j.get("traces").get(2).get("status").asText());
    }

    @Test
    void infoJsonHasEveryDocumentedKey() throws IOException {
        CliRun r = run("info", golden.toString(), "--json");
        assertEquals(ExitCode.OK, r.code(), r.err());
        JsonNode j = json(r.out());
        assertEquals(INFO, keys(j));
        assertEquals("spacetow.info/1", j.get("schema").asText());
        assertEquals("level1", j.get("level").asText());
        assertEquals(452, j.get("updates").asLong());
        assertEquals(1, j.get("seed").asLong());
        assertEquals(1, j.get("eventKinds").get("crash").asLong());
        assertTrue(j.get("config").get("iterations").isNumber(), j.get("config").toString());
    }

    @Test
    void goldenVerifyJsonEmbedsTheDiffOfEachFailure() throws IOException {
        Path repo = dir.resolve("repo");
        GoldenFixtures.copy(repo, "level1-crash", "level2-crash");
        Files.writeString(repo.resolve("golden/stray.mcap"), "x");
        Path script = repo.resolve("fixtures/inputs/level2-crash.txt");
        Files.writeString(script, Files.readString(script).replaceFirst("(?m)^1 up", "1 none\n1 up"));
        Path junit = dir.resolve("golden.xml");
        GoldenCli r = GoldenCli.run(Map.of(), "golden", "verify", "--root", repo.toString(), "--ci", "--json", "--junit",
                junit.toString());
        assertEquals(ExitCode.DIVERGED, r.code(), r.err());
        JsonNode j = json(r.out());
        assertEquals(GOLDEN_VERIFY, keys(j));
        assertEquals("spacetow.golden-verify/1", j.get("schema").asText());
        assertFalse(j.get("passed").asBoolean());
        assertTrue(j.get("ci").asBoolean());
        JsonNode ok = j.get("goldens").get(0);
        assertEquals(GOLDEN, keys(ok));
        assertEquals("ok", ok.get("status").asText());
        assertTrue(ok.get("diff").isNull() && ok.get("fresh").isNull());
        JsonNode diverged = j.get("goldens").get(1);
        assertEquals("diverged", diverged.get("status").asText());
        assertEquals("target/golden-actual/level2-crash.mcap", diverged.get("fresh").asText());
        assertEquals("spacetow.diff/2", diverged.get("diff").get("schema").asText());
        assertTrue(diverged.get("diff").get("strictMetadata").asBoolean());
        assertEquals("stray.mcap", j.get("orphans").get(0).asText());
        junit(junit, diverged.get("summary").asText());
    }

    /** The JUnit report of the run above: one case per golden, the failure's message the story summary. */
    private static void junit(Path file, String summary) throws IOException {
        Document doc;
        try {
            doc = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(file.toFile());
        } catch (Exception e) {
            throw new AssertionError("not well-formed XML: " + Files.readString(file), e);
        }
        Element suite = doc.getDocumentElement();
        assertEquals("testsuite", suite.getTagName());
        assertEquals("golden", suite.getAttribute("name"));
        assertEquals("4", suite.getAttribute("tests"), "two goldens, the orphan check, the pending check");
        assertEquals("2", suite.getAttribute("failures"));
        NodeList cases = suite.getElementsByTagName("testcase");
        assertEquals("level1/level1-crash", ((Element) cases.item(0)).getAttribute("name"));
        assertEquals(0, ((Element) cases.item(0)).getElementsByTagName("failure").getLength());
        Element failure = (Element) ((Element) cases.item(1)).getElementsByTagName("failure").item(0);
        assertEquals("DIVERGED: " + summary, failure.getAttribute("message"));
        assertTrue(failure.getTextContent().contains("reproduce: ./spacetow golden verify --only level2-crash"));
        assertEquals(GoldenVerifyOutcome.ORPHANS_CASE, ((Element) cases.item(2)).getAttribute("name"));
    }

    @Test
    void replayAndVerifyWriteJUnitToo() throws Exception {
        Path file = dir.resolve("replay.xml");
        assertEquals(ExitCode.DIVERGED, run("replay", divergent.toString(), "--junit", file.toString()).code());
        Element suite = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(file.toFile()).getDocumentElement();
        assertEquals("1", suite.getAttribute("failures"));
        Element failure = (Element) suite.getElementsByTagName("failure").item(0);
        assertTrue(failure.getAttribute("message").startsWith("first divergence at update 1"), failure.getAttribute("message"));
        Path all = dir.resolve("verify.xml");
        run("verify", golden.toString(), dir.resolve("nothing.mcap").toString(), "--junit", all.toString());
        Element verify = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(all.toFile()).getDocumentElement();
        assertEquals("2", verify.getAttribute("tests"));
        assertEquals("1", verify.getAttribute("errors"), "an unreadable trace is an error");
        CliRun noDir = run("replay", golden.toString(), "--junit", dir.resolve("no/such/dir/r.xml").toString());
        assertEquals(ExitCode.BAD_INPUT, noDir.code());
        assertTrue(noDir.err().startsWith("spacetow: --junit "), noDir.err());
    }

    @Test
    void recordWithoutASeedDiffsCleanAgainstItsGolden() {
        Path out = dir.resolve("l1-crash.mcap");
        Path root = GoldenFixtures.repo().root();
        assertEquals(ExitCode.OK, run("record", "--level", "1", "--input",
                root.resolve("fixtures/inputs/level1-crash.txt").toString(), "--out", out.toString()).code());
        CliRun diff = run("diff", golden.toString(), out.toString(), "--strict-metadata");
        assertEquals(ExitCode.OK, diff.code(), diff.out());
        CliRun seeded = run("record", "--level", "1", "--input", root.resolve("fixtures/inputs/level1-crash.txt").toString(),
                "--out", dir.resolve("seed0.mcap").toString(), "--seed", "0");
        assertEquals(ExitCode.OK, seeded.code());
        CliRun other = run("diff", golden.toString(), dir.resolve("seed0.mcap").toString(), "--ignore", "seed");
        assertTrue(other.out().contains("outcome: both still running"), other.out());
        assertFalse(other.out().contains("metadata seed"), other.out());
    }
}
