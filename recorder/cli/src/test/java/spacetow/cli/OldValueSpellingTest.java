package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.golden.GoldenFixtures;
import spacetow.golden.GoldenRepo;

/**
 * Values spelt as they were before kebab-case (SEMI_IMPLICIT_EULER, thisIteration, partialTanh)
 * still read, in scene and level files, in --config (of record, sim and golden add) and in the
 * golden manifest, each with one deprecation notice per run naming where it was, the old value and
 * the new spelling; the kebab-case spellings print nothing.
 */
class OldValueSpellingTest {
    @TempDir
    Path dir;

    private static Path repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "../..")).resolve(relative);
    }

    /** The pendulum scene with its world and connectors spelt as given. */
    private Path scene(String integrator, String timing, String rule) throws IOException {
        String text = Files.readString(repo("fixtures/scenes/pendulum.json"))
                .replace("\"substeps\": 2 }", "\"substeps\": 2, \"integrator\": \"" + integrator
                        + "\", \"contacts\": { \"impulseTiming\": \"" + timing + "\" } }")
                .replace("\"truncation\": { \"rule\": \"none\" }", rule.equals("none") ? "\"truncation\": { \"rule\": \"none\" }"
                        : "\"truncation\": { \"rule\": \"" + rule + "\", \"limit\": 1000, \"safe\": 0.5 }");
        return Files.writeString(dir.resolve("old.json"), text);
    }

    /** {@code old.json:line:col} of the first {@code "value"} in {@code file}, counting from 1. */
    private static String at(Path file, String value) throws IOException {
        List<String> lines = Files.readAllLines(file);
        for (int i = 0; i < lines.size(); i++) {
            int column = lines.get(i).indexOf("\"" + value + "\"");
            if (column >= 0) {
                return "old.json:" + (i + 1) + ":" + (column + 1);
            }
        }
        throw new AssertionError(value + " not in " + file);
    }

    private static String notice(String where, String old, String current) {
        return "spacetow: note: " + where + old + " is deprecated and will be removed; use " + current;
    }

    @Test
    void oldSpellingsInASceneFileStillReadWithOneNoticeEach() throws IOException {
        Path old = scene("SEMI_IMPLICIT_EULER", "thisIteration", "partialTanh");
        CliRun r = run("sim", old.toString(), "--updates", "20", "-o", dir.resolve("old.mcap").toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        // In the order the reader meets them: the world's contact settings before its integrator.
        assertEquals(List.of(
                notice(at(old, "thisIteration") + ": ", "thisIteration", "this-iteration"),
                notice(at(old, "SEMI_IMPLICIT_EULER") + ": ", "SEMI_IMPLICIT_EULER", "semi-implicit-euler"),
                notice(at(old, "partialTanh") + ": ", "partialTanh", "partial-tanh")), r.err().strip().lines().toList());

        Path current = scene("semi-implicit-euler", "this-iteration", "partial-tanh");
        CliRun c = run("sim", current.toString(), "--updates", "20", "-o", dir.resolve("new.mcap").toString());
        assertEquals(ExitCode.OK, c.code(), c.err());
        assertEquals("", c.err(), "the current spellings print nothing");
        assertEquals(r.out().substring(r.out().indexOf("final hash")).replace("old.mcap", ""),
                c.out().substring(c.out().indexOf("final hash")).replace("new.mcap", ""), "the same run");
    }

    @Test
    void anOldSpellingInConfigIsNoticedOnceEvenWhenTheFileRepeatsIt() throws IOException {
        Path old = scene("SEMI_IMPLICIT_EULER", "next-iteration", "none");
        CliRun r = run("sim", old.toString(), "--updates", "20", "-o", dir.resolve("c.mcap").toString(),
                "--config", "integrator=SEMI_IMPLICIT_EULER", "--config", "impulseTiming=thisIteration");
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertEquals(List.of(
                notice("--config ", "integrator=SEMI_IMPLICIT_EULER", "integrator=semi-implicit-euler"),
                notice("--config ", "impulseTiming=thisIteration", "impulseTiming=this-iteration")),
                r.err().strip().lines().toList());
    }

    @Test
    void anOldSpellingInALevelFileIsNoticedByRecord() throws IOException {
        String text = Files.readString(repo("game/src/main/resources/spacetow/levels/level1.json"));
        String world = "\"world\": {";
        int i = text.indexOf(world);
        Path level = Files.writeString(dir.resolve("old.json"), text.substring(0, i + world.length())
                + " \"integrator\": \"IMPROVED_EULER\"," + text.substring(i + world.length()));
        CliRun r = run("record", "--level-file", level.toString(), "--input",
                repo("fixtures/inputs/level1-crash.txt").toString(), "--out", dir.resolve("l.mcap").toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertEquals(notice(at(level, "IMPROVED_EULER") + ": ", "IMPROVED_EULER", "improved-euler"), r.err().strip());
    }

    @Test
    void goldenAddNoticesAnOldSpellingInConfigAndStoresTheCurrentOne() throws IOException {
        Path root = dir.resolve("repo");
        GoldenFixtures.copy(root, "level1-crash");
        String script = root.resolve("fixtures/inputs/level1-crash.txt").toString();
        CliRun add = run("golden", "add", "level1-euler", "--level", "1", "--input", script, "--config",
                "integrator=SEMI_IMPLICIT_EULER", "--root", root.toString(), "--no-ci");
        assertEquals(ExitCode.OK, add.code(), add.err());
        assertEquals(notice("--config ", "integrator=SEMI_IMPLICIT_EULER", "integrator=semi-implicit-euler"),
                add.err().strip());
        CliRun accept = run("golden", "accept", "level1-euler", "--root", root.toString(), "--no-ci");
        assertEquals(ExitCode.OK, accept.code(), accept.err());
        assertEquals("", accept.err(), "the manifest now holds the current spelling");
        assertEquals(Map.of("integrator", "semi-implicit-euler"),
                GoldenRepo.at(root).manifest().entry("level1-euler").config());
    }

    @Test
    void anOldSpellingInTheGoldenManifestIsNoticedByTheGoldenCommands() throws IOException {
        Path root = dir.resolve("repo");
        GoldenFixtures.withManifestConfig(GoldenFixtures.copy(root, "level1-crash"),
                Map.of("impulseTiming", "thisIteration"));
        for (String command : List.of("pending", "verify")) {
            CliRun r = run("golden", command, "--root", root.toString(), "--no-ci");
            assertEquals(notice("golden/manifest.json (level1-crash) ", "impulseTiming=thisIteration",
                    "impulseTiming=this-iteration"), r.err().strip().lines().findFirst().orElse(""), "golden " + command);
        }
    }
}
