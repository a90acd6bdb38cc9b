package spacetow.cli.bench;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.cli.CliRun;
import spacetow.cli.ExitCode;

/** {@code spacetow bench scene} and {@code spacetow bench accuracy --quick}: exit codes, output, files. */
class BenchCommandsTest {
    /** What `bench scene cave` (fast preset) ends on; the scene is deterministic, so this is exact. */
    static final String CAVE_FAST_HASH = "7e340d3ee3f3035b";
    /** The same with sleeping: the ship has come to rest and sleeps, so the end state differs. */
    static final String CAVE_FAST_SLEEP_HASH = "af035905a27ee374";

    @Test
    void caveScenePrintsTheDocumentedLineWithItsPinnedHash() {
        CliRun r = run("bench", "scene", "cave");
        assertEquals(ExitCode.OK, r.code(), r.err());
        String line = r.out().strip();
        assertTrue(line.matches("scene=cave us_per_update=\\d+\\.\\d hash=[0-9a-f]{16} max_penetration=\\d+\\.\\d{6} bytes_per_update=\\d+ steady_bytes_per_update=\\d+"), line);
        assertTrue(line.contains("hash=" + CAVE_FAST_HASH), "actual line: " + line);
    }

    /**
     * With {@code --sleep} the ship, bouncing with restitution 1 but losing energy to friction
     * during each impact (docs/collision.md, Restitution), comes to rest about halfway through the
     * run and falls asleep: the line reports the update and the cost of the all-asleep updates,
     * and the run ends on its own pinned hash, different from the one without sleeping.
     */
    @Test
    void caveSceneWithSleepingFallsAsleepOnceTheShipRests() {
        CliRun r = run("bench", "scene", "cave", "--sleep");
        assertEquals(ExitCode.OK, r.code(), r.err());
        String line = r.out().strip();
        assertTrue(line.matches("scene=cave us_per_update=\\d+\\.\\d hash=[0-9a-f]{16} max_penetration=\\d+\\.\\d{6} bytes_per_update=\\d+ steady_bytes_per_update=\\d+ asleep_at=\\d+ all_asleep_us=\\d+\\.\\d+ all_asleep_us_per_1000=\\d+\\.\\d+"), line);
        assertTrue(line.contains("hash=" + CAVE_FAST_SLEEP_HASH), "actual line: " + line);
        assertFalse(CAVE_FAST_SLEEP_HASH.equals(CAVE_FAST_HASH));
    }

    @Test
    void unknownSceneIsBadInputNamingTheChoices() {
        CliRun r = run("bench", "scene", "moon");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: scene must be one of rain, pyramid, cave but was moon", r.err().strip());
    }

    @Test
    void unknownPresetIsBadInputNamingTheChoices() {
        CliRun r = run("bench", "scene", "cave", "--preset", "turbo");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --preset: preset must be one of fast, balanced, accurate but was 'turbo'", r.err().strip());
    }

    @Test
    void unknownRecordBenchRowIsBadInputNamingTheRows() {
        CliRun r = run("bench", "record", "--rows", "level1,levle1");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --rows: row must be one of level1, level1+c, level1+fc, level2, level3, 1000body,"
                + " 1000+f, longplay but was 'levle1'", r.err().strip());
    }

    @Test
    void unknownRecordBenchPresetIsBadInputNamingThePresets() {
        CliRun r = run("bench", "record", "--rows", "level1", "--preset", "accurate");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --preset: preset must be one of default, fast but was 'accurate'", r.err().strip());
    }

    /** {@code --setting} spelt as fast's knobs runs the same world as {@code --preset fast}: the same pinned hash. */
    @Test
    void settingSpeltAsFastsKnobsEndsOnFastsHash() {
        CliRun r = run("bench", "scene", "cave", "--setting", "rk4/2/2/8/3/this");
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertTrue(r.out().contains("hash=" + CAVE_FAST_HASH), "actual line: " + r.out());
    }

    @Test
    void malformedSettingIsBadInputNamingThePartAndWhatItMustBe() {
        CliRun r = run("bench", "scene", "cave", "--setting", "sie/1/0/4/1/this");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --setting: setting 'sie/1/0/4/1/this': substeps must be an integer from 1 to 10000 but was '0'",
                r.err().strip());
        assertEquals("", r.out());
    }

    /** The spring's options move a soft run's result, and at the engine's defaults change nothing. */
    @Test
    void contactSpringOptionsSetTheSoftStepsSpring() {
        CliRun plain = run("bench", "scene", "cave", "--setting", "soft/1/4/1/3/relax");
        CliRun defaults = run("bench", "scene", "cave", "--setting", "soft/1/4/1/3/relax", "--contact-hertz", "30",
                "--damping-ratio", "10");
        CliRun stiffer = run("bench", "scene", "cave", "--setting", "soft/1/4/1/3/relax", "--contact-hertz", "60",
                "--damping-ratio", "1");
        assertEquals(ExitCode.OK, stiffer.code(), stiffer.err());
        assertEquals(hashOf(plain.out()), hashOf(defaults.out()));
        assertFalse(hashOf(plain.out()).equals(hashOf(stiffer.out())), stiffer.out());
    }

    @Test
    void contactSpringOptionsNeedASoftSettingAndAValidValue() {
        CliRun rigid = run("bench", "scene", "cave", "--contact-hertz", "60");
        assertEquals(ExitCode.BAD_INPUT, rigid.code());
        assertEquals("spacetow: --contact-hertz needs a soft --setting, e.g. soft/1/4/1/3/relax", rigid.err().strip());
        CliRun negative = run("bench", "scene", "cave", "--setting", "soft/1/4/1/3/relax", "--damping-ratio", "-1");
        assertEquals(ExitCode.BAD_INPUT, negative.code());
        assertEquals("spacetow: soft step dampingRatio must be >= 0 and finite but was -1.0", negative.err().strip());
        assertEquals("", negative.out());
    }

    private static String hashOf(String line) {
        return line.replaceAll("(?s).*hash=([0-9a-f]{16}).*", "$1");
    }

    @Test
    void settingAndPresetTogetherAreBadInput() {
        CliRun r = run("bench", "scene", "cave", "--setting", "sie/1/1/4/1/this", "--preset", "fast");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --setting and --preset cannot both be given: --setting names every solver knob",
                r.err().strip());
    }

    @Test
    void updateBenchmarkPrintsARowPerIntegratorWithCollisionsOffAndOn() {
        CliRun r = run("bench", "update", "--warmup", "3", "--measured", "2");
        assertEquals(ExitCode.OK, r.code(), r.err());
        List<String> lines = r.out().strip().lines().toList();
        assertTrue(lines.get(0).startsWith("integrator") && lines.get(0).contains("bytes/update"), r.out());
        assertEquals(1 + 2 * crappy.dynamics.Integrator.values().length, lines.size(), r.out());
        assertTrue(lines.stream().skip(1).allMatch(l -> l.contains(" 100 ")), "100 moving bodies per row: " + r.out());
    }

    @Test
    void updateBenchmarkRejectsANonPositiveMeasuredCount() {
        CliRun r = run("bench", "update", "--measured", "0");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --measured must be >= 1 update but was 0", r.err().strip());
    }

    @Test
    void benchWithoutSubcommandListsThem() {
        CliRun r = run("bench");
        assertEquals(ExitCode.OK, r.code());
        assertTrue(r.out().contains("accuracy") && r.out().contains("scene"), r.out());
    }

    @Test
    void quickStudyWritesCsvTablesAndPlots(@TempDir Path dir) throws IOException {
        Path out = dir.resolve("accuracy");
        CliRun r = run("bench", "accuracy", "--quick", "--out-dir", out.toString());
        assertEquals(ExitCode.OK, r.code(), r.err());
        List<String> csv = Files.readAllLines(out.resolve("results.csv"));
        assertEquals("scene,error_kind,integrator,iterations,substeps,velocity_passes,position_passes,timing,"
                + "sleep,ns_per_sim_s,error,energy_drift,max_penetration,stable,frontier,note", csv.get(0));
        // 9 reference scenes, each at the quick grid (3 integrators × 2 × 2), one same-iteration point per
        // integrator (1 iteration, 1 sub-step, 8 velocity and 3 position passes), one soft-step point
        // (soft/1/4/1/3/relax), the 3 presets, the engine's built-in defaults and the fast preset with
        // sleeping on; level 1 at all of them too
        long scenes = csv.stream().skip(1).map(l -> l.substring(0, l.indexOf(','))).distinct().count();
        assertEquals(10, scenes);
        assertEquals(1 + 10 * (3 * 2 * 2 + 3 + 1 + 3 + 1 + 1), csv.size());
        assertEquals(10, csv.stream().filter(l -> l.contains(",soft,1,4,1,3,relax,")).count(), "the soft point everywhere");
        assertTrue(csv.stream().anyMatch(l -> l.endsWith(",true,true,")), "some stable frontier point");
        for (String integrator : List.of("sie", "heun", "rk4")) {
            String point = "stack,position_m," + integrator + ",1,1,8,3,this,";
            assertEquals(1, csv.stream().filter(l -> l.startsWith(point)).count(), point);
        }
        assertEquals(3, csv.stream().filter(l -> l.startsWith("level1,") && l.contains(",1,1,8,3,this,")).count(),
                "level 1 runs the same-iteration points too");
        String md = Files.readString(out.resolve("results.md"));
        assertTrue(md.contains("## Pareto frontiers"));
        assertTrue(md.contains("rk4/1/1/8/3/this"), "same-iteration point named in the tables");
        List<String> stages = Files.readAllLines(out.resolve("stages.csv"));
        assertEquals("level,integrator,iterations,substeps,velocity_passes,position_passes,timing,sleep,"
                + "skipped_ns_per_sim_s,full_ns_per_sim_s,saving,identical", stages.get(0));
        assertTrue(stages.get(1).startsWith("level1,sie,100,2,4,2,next,"), stages.get(1));
        for (String scene : List.of("free_fall", "pendulum", "stack", "level1")) {
            byte[] png = Files.readAllBytes(out.resolve(scene + ".png"));
            assertTrue(png.length > 1000 && png[1] == 'P' && png[2] == 'N' && png[3] == 'G', scene + ".png");
        }
        try (var left = Files.list(dir)) {
            assertEquals(List.of(out), left.toList(), "no temporary directory left behind");
        }
        try (var left = Files.list(out)) {
            assertTrue(left.noneMatch(p -> p.toString().endsWith(".partial") || p.toString().endsWith(".lock")),
                    "no temporary or lock file left behind");
        }
        byte[] csvBytes = Files.readAllBytes(out.resolve("results.csv"));
        CliRun again = run("bench", "accuracy", "--quick", "--out-dir", out.toString());
        assertEquals(ExitCode.BAD_INPUT, again.code());
        assertEquals("spacetow: --out-dir " + out + " already holds a study (results.csv); pass -f/--force to replace it",
                again.err().strip());
        assertArrayEquals(csvBytes, Files.readAllBytes(out.resolve("results.csv")));
    }

    @Test
    void theStudyGoesToTheBuildFolderUnlessDocsAreAskedForByName() {
        Path root = Path.of("/repo");
        assertEquals(root.resolve("target/bench/accuracy"), ReportDirectory.folder(root, "accuracy", false, null));
        assertEquals(root.resolve("docs/accuracy"), ReportDirectory.folder(root, "accuracy", true, null));
        assertEquals(Path.of("elsewhere"), ReportDirectory.folder(root, "accuracy", false, Path.of("elsewhere")));
    }

    @Test
    void outputPathThatIsAFileIsBadInput(@TempDir Path dir) throws IOException {
        Path file = Files.writeString(dir.resolve("taken"), "x");
        CliRun r = run("bench", "accuracy", "--quick", "--out", file.toString());
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertTrue(r.err().startsWith("spacetow: note: --out is deprecated and will be removed; use --out-dir\n"), r.err());
        assertTrue(r.err().strip().endsWith("exists and is not a directory"), r.err());
    }
}
