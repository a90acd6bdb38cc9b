package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.world.Preset;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.mcap.McapRecord;
import spacetow.mcap.McapStreamReader;
import spacetow.mcap.Message;
import spacetow.mcap.ReadOptions;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/** The contact settings on the command line: chosen with --config or --preset, kept in the trace, replayed from it. */
class ContactSettingsCommandsTest {
    private static final String CONTACT_FIELDS =
            "\"velocityPasses\":8,\"positionPasses\":3,\"impulseTiming\":\"THIS_ITERATION\"";

    @TempDir
    Path dir;

    private static String repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve(relative).toString();
    }

    /**
     * Level 1's crash script (the ship hits the cave wall, debris lands), keyframes every 100
     * updates, debris seed 0 (the debris these tests were written with; record's default is now 1).
     */
    private CliRun recordLevel1(Path out, String... config) {
        String[] base = {"record", "--level", "1", "--input", repo("fixtures/inputs/level1-crash.txt"), "--out",
            out.toString(), "--keyframe-every", "100", "--seed", "0"};
        return CliRun.runOk(base, config);
    }

    @Test
    void aTraceRecordedWithOtherContactSettingsVerifiesAndResumesFromItsKeyframes() throws IOException {
        Path custom = dir.resolve("custom.mcap");
        recordLevel1(custom, "--config", "impulseTiming=THIS_ITERATION", "--config", "velocityPasses=8",
                "--config", "positionPasses=3");
        CliRun verify = run("verify", custom.toString());
        assertEquals(ExitCode.OK, verify.code(), verify.out() + verify.err());
        assertTrue(verify.out().contains("1 of 1 traces ok"), verify.out());
        CliRun from = run("replay", custom.toString(), "--from", "250");
        assertEquals(ExitCode.OK, from.code(), from.out() + from.err());
        assertTrue(from.out().contains("resumed at keyframe 200"), from.out());

        // The settings reach the engine: the same script under the defaults ends in another state,
        // so the zero divergences above are the stored settings being replayed, not an idle knob.
        Path plain = dir.resolve("plain.mcap");
        recordLevel1(plain);
        Trace a = TraceReader.read(custom);
        Trace b = TraceReader.read(plain);
        assertNotEquals(a.states().lastEntry().getValue().hash(), b.states().lastEntry().getValue().hash());
    }

    @Test
    void theStoredConfigurationCarriesTheContactSettings() throws IOException {
        Path custom = dir.resolve("custom.mcap");
        recordLevel1(custom, "--config", "impulseTiming=this_iteration", "--config", "velocityPasses=8",
                "--config", "positionPasses=3");
        Trace trace = TraceReader.read(custom);
        assertEquals(new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION), trace.run().config().contacts());
        assertTrue(trace.runMetadata().get("world_config").endsWith("\"integrator\":\"SEMI_IMPLICIT_EULER\","
                + CONTACT_FIELDS + "}"), trace.runMetadata().get("world_config"));
        assertTrue(trace.keyframes().firstEntry().getValue().path("world").path("config").toString()
                .contains(CONTACT_FIELDS), "keyframes carry them too");
        CliRun info = run("info", custom.toString());
        assertEquals(ExitCode.OK, info.code(), info.err());
        assertTrue(info.out().contains(CONTACT_FIELDS), info.out());
    }

    @Test
    void defaultContactSettingsLeaveTheStoredConfigurationAsBefore() throws IOException {
        Path explicit = dir.resolve("explicit.mcap");
        recordLevel1(explicit, "--config", "velocityPasses=4", "--config", "positionPasses=2",
                "--config", "impulseTiming=nextIteration");
        Path plain = dir.resolve("plain.mcap");
        recordLevel1(plain);
        String config = TraceReader.read(explicit).runMetadata().get("world_config");
        assertFalse(config.contains("Passes") || config.contains("impulseTiming"), config);
        // Chunks close by wall time too, so the bytes may differ; the messages may not.
        assertEquals(messages(plain), messages(explicit), "the same run, the same messages");
    }

    @Test
    void aSceneTakesContactSettingsToo() {
        Path out = dir.resolve("p.mcap");
        CliRun r = run("sim", repo("fixtures/scenes/pendulum.json"), "--updates", "30", "--out", out.toString(),
                "--config", "positionPasses=0");
        assertEquals(ExitCode.OK, r.code(), r.err());
        CliRun info = run("info", out.toString());
        assertTrue(info.out().contains("\"velocityPasses\":4,\"positionPasses\":0,\"impulseTiming\":\"NEXT_ITERATION\""),
                info.out());
        assertEquals(ExitCode.OK, run("replay", out.toString()).code());
    }

    /** The soft step from --config entries, in any order: stored in the trace and in its keyframes, replayed from both. */
    @Test
    void aSoftStepRunIsStoredAndReplayedFromItsKeyframes() throws IOException {
        Path out = dir.resolve("soft.mcap");
        CliRun r = run("sim", repo("fixtures/scenes/sleeping-stack.json"), "--updates", "150", "--out", out.toString(),
                "--keyframe-every", "50", "--config", "velocityPasses=1", "--config", "softStep=true",
                "--config", "iterations=1", "--config", "substeps=4", "--config", "relax=true");
        assertEquals(ExitCode.OK, r.code(), r.err());
        Trace trace = TraceReader.read(out);
        assertTrue(trace.run().config().contacts().soft(), trace.runMetadata().get("world_config"));
        assertEquals(1, trace.run().config().contacts().velocityPasses());
        assertTrue(trace.keyframes().firstEntry().getValue().path("world").path("config").toString()
                .contains("\"softStep\":true"), "keyframes carry it too");
        assertEquals(ExitCode.OK, run("replay", out.toString()).code());
        assertEquals(ExitCode.OK, run("replay", out.toString(), "--from", "120").code());
    }

    @Test
    void aSceneFilesContactSettingsAreRecordedAndOverriddenByConfigEntries() throws IOException {
        String pendulum = Files.readString(Path.of(repo("fixtures/scenes/pendulum.json")));
        String world = "\"iterations\": 100, \"substeps\": 2 }";
        assertTrue(pendulum.contains(world));
        Path scene = dir.resolve("stacked.json");
        Files.writeString(scene, pendulum.replace(world, "\"iterations\": 100, \"substeps\": 2,"
                + " \"contacts\": { \"velocityPasses\": 8, \"positionPasses\": 3, \"impulseTiming\": \"thisIteration\" } }"));
        Path fromFile = dir.resolve("file.mcap");
        CliRun r = run("sim", scene.toString(), "--updates", "150", "--out", fromFile.toString(), "--keyframe-every", "50");
        assertEquals(ExitCode.OK, r.code(), r.err());
        Trace trace = TraceReader.read(fromFile);
        assertTrue(trace.runMetadata().get("world_config").contains(CONTACT_FIELDS),
                trace.runMetadata().get("world_config"));
        assertEquals(ExitCode.OK, run("replay", fromFile.toString(), "--from", "120").code());

        Path overridden = dir.resolve("overridden.mcap");
        CliRun o = run("sim", scene.toString(), "--updates", "150", "--out", overridden.toString(),
                "--config", "impulseTiming=NEXT_ITERATION");
        assertEquals(ExitCode.OK, o.code(), o.err());
        assertEquals(new ContactSettings(8, 3, ImpulseTiming.NEXT_ITERATION),
                TraceReader.read(overridden).run().config().contacts());
    }

    @Test
    void aPresetPutsItsContactSettingsIntoTheOverrides() {
        for (Preset preset : Preset.values()) {
            RecordingOptionsMixin options = new RecordingOptionsMixin();
            options.preset = PresetNames.label(preset);
            Map<String, String> overrides = options.configOverrides();
            assertEquals(Integer.toString(preset.contacts().velocityPasses()), overrides.get("velocityPasses"));
            assertEquals(Integer.toString(preset.contacts().positionPasses()), overrides.get("positionPasses"));
            assertEquals(spacetow.level.EnumNames.kebab(preset.contacts().timing()), overrides.get("impulseTiming"));
        }
        RecordingOptionsMixin options = new RecordingOptionsMixin();
        options.preset = "fast";
        options.config.put("velocityPasses", "9");
        assertEquals("9", options.configOverrides().get("velocityPasses"), "--config entries win over the preset");
    }

    @Test
    void badContactValuesAreOneLineNamingKeyValueAndExpectation() {
        Path out = dir.resolve("never.mcap");
        String[][] cases = {
            {"velocityPasses=0", "spacetow: --config velocityPasses=0: contact velocityPasses must be >= 1 but was 0"},
            {"positionPasses=-1", "spacetow: --config positionPasses=-1: contact positionPasses must be >= 0 but was -1"},
            {"velocityPasses=many", "spacetow: --config velocityPasses=many: velocityPasses must be an integer but was 'many'"},
            {"impulseTiming=SOON", "spacetow: --config impulseTiming=SOON: impulseTiming must be one of next-iteration,"
                    + " this-iteration but was 'SOON'"},
            {"contactHertz=0", "spacetow: --config contactHertz=0: soft step contactHertz must be > 0 and finite but"
                    + " was 0.0"},
            {"contactDampingRatio=-2", "spacetow: --config contactDampingRatio=-2: soft step dampingRatio must be >= 0"
                    + " and finite but was -2.0"},
            {"pushOutSpeed=fast", "spacetow: --config pushOutSpeed=fast: pushOutSpeed must be a number but was 'fast'"},
            {"softStep=yes", "spacetow: --config softStep=yes: softStep must be true or false but was 'yes'"},
        };
        for (String[] c : cases) {
            CliRun.assertRejected(out, c[1], "sim", repo("fixtures/scenes/pendulum.json"), "--updates", "5", "--out",
                    out.toString(), "--config", c[0]);
        }
    }

    private static List<Message> messages(Path file) throws IOException {
        List<Message> messages = new ArrayList<>();
        try (InputStream in = Files.newInputStream(file)) {
            McapStreamReader reader = new McapStreamReader(in, ReadOptions.defaults());
            for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                if (r instanceof Message m) {
                    messages.add(m);
                }
            }
        }
        return messages;
    }
}
