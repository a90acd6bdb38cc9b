package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;

/**
 * Format-1 traces (still written on request) through the official Python MCAP reader (mcap 1.6.0, CRCs on) and python jsonschema:
 * every message against its channel's schema, the Foxglove ones against the shipped published
 * schemas (recorder/trace/src/test/interop/check_traces.py; check-traces.sh also compares those with the
 * npm package). Skipped without python3, mcap 1.6.0 and jsonschema, except in CI (CI=true), where
 * it fails: CI installs them.
 */
class TraceInteropTest {
    @TempDir
    Path dir;

    @Test
    void formatOneTracesPassTheOfficialReaderAndTheirSchemas() throws IOException, InterruptedException {
        requirePython();
        List<String> command = new ArrayList<>(List.of("python3",
                TraceFiles.root().resolve("recorder/trace/src/test/interop/check_traces.py").toString()));
        String shipped = TraceFiles.root().resolve("recorder/trace/src/main/resources/spacetow/trace/foxglove").toString();
        command.add(shipped);
        command.add(shipped);
        // Every 5th state keeps the Python side quick; the shape of the messages is the same.
        RecordingOptions options = RecordingOptions.defaults().withFoxglove(true).withKeyframeEvery(100).withStateEvery(5)
                .withFormatVersion(TraceFormat.VERSION_1);
        for (int level = 1; level <= 3; level++) {
            Path scriptFile = TraceFiles.script(level, "crash");
            InputScript script = TraceFiles.script(scriptFile);
            Path out = dir.resolve("level" + level + ".mcap");
            Recorder.record(Runs.level(level, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile),
                    Map.of(), 7), script.frames(), script.size(), options, out);
            command.add(out.toString());
        }
        Path scene = dir.resolve("pendulum.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 300, options, scene);
        command.add(scene.toString());
        // Contact settings other than the defaults are written, so that trace embeds the keyframe
        // schema that allows them; the checker holds its keyframes to it.
        Path contacts = dir.resolve("pendulum-contacts.mcap");
        RunInfo pendulum = TraceFiles.pendulum();
        RunInfo custom = new RunInfo(pendulum.kind(), pendulum.sourceFile(), pendulum.sourceText(),
                pendulum.config().withContacts(new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION)),
                pendulum.seed(), pendulum.inputSource(), pendulum.inputSha256());
        Recorder.record(custom, List.of(), 300, options, contacts);
        command.add(contacts.toString());
        Path log = dir.resolve("python.log");
        Process process = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertTrue(process.waitFor(300, TimeUnit.SECONDS), "check_traces.py did not finish within 300 s");
        String output = Files.readString(log);
        assertEquals(0, process.exitValue(), output);
        assertTrue(output.contains("5 traces checked"), output);
    }

    private static void requirePython() throws InterruptedException {
        String problem = probe();
        if (problem == null) {
            return;
        }
        if ("true".equals(System.getenv("CI"))) {
            fail(problem);
        }
        Assumptions.abort(problem);
    }

    /** Null when python3 has mcap 1.6.0 and jsonschema, else what is missing. */
    private static String probe() throws InterruptedException {
        try {
            Process process = new ProcessBuilder("python3", "-c",
                    "from importlib.metadata import version; import jsonschema; print(version('mcap'))")
                    .redirectErrorStream(true).start();
            String out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
            if (!process.waitFor(60, TimeUnit.SECONDS)) {
                process.destroyForcibly();
                return "no answer from python3 within 60 s";
            }
            return process.exitValue() == 0 && out.equals("1.6.0") ? null
                    : "python3 with mcap 1.6.0 and jsonschema is needed (pip install mcap==1.6.0 jsonschema), found: " + out;
        } catch (IOException e) {
            return "no python3 (" + e.getMessage() + ")";
        }
    }
}
