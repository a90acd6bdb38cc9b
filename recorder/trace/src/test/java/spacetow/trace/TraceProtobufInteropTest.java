package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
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
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * Format-2 traces with every channel (Foxglove's included) decoded outside Java: by the official
 * Python MCAP reader with mcap-protobuf-support 0.6.0 (check_v2_python.py) and by @mcap/core with
 * protobufjs in Node (check_v2_node.js, modules in {@code SPACETOW_INTEROP_NODE_MODULES}). Both
 * compare the /input, /state, /events and /contacts values with what the Java reader read, doubles
 * by bits (the traces are recorded with contacts, so /contacts and /foxglove/contacts are there too).
 * Skipped when the tools are missing, except in CI (CI=true), where it fails: .ci/run installs them.
 */
class TraceProtobufInteropTest {
    private static final Path INTEROP = TraceFiles.root().resolve("recorder/trace/src/test/interop");

    @TempDir
    Path dir;

    @Test
    void everyMessageDecodesInPythonAndNodeWithTheSameBits() throws IOException, InterruptedException {
        String problem = missingTools();
        if (problem != null) {
            if ("true".equals(System.getenv("CI"))) {
                fail(problem);
            }
            Assumptions.abort(problem);
        }
        List<String> pairs = new ArrayList<>();
        RecordingOptions options = RecordingOptions.defaults().withFoxglove(true).withKeyframeEvery(100).withStateEvery(5)
                .withContacts(true);
        for (int level = 1; level <= 3; level++) {
            Path scriptFile = TraceFiles.script(level, "crash");
            InputScript script = TraceFiles.script(scriptFile);
            Path out = dir.resolve("level" + level + ".mcap");
            Recorder.record(Runs.level(level, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile),
                    Map.of(), 7), script.frames(), script.size(), options, out);
            pairs.add(out.toString());
            pairs.add(expected(out).toString());
        }
        Path scene = dir.resolve("pendulum.mcap");
        Recorder.record(TraceFiles.pendulum(), List.of(), 300, options.withStateEvery(1), scene);
        pairs.add(scene.toString());
        pairs.add(expected(scene).toString());

        List<String> python = new ArrayList<>(List.of("python3", INTEROP.resolve("check_v2_python.py").toString()));
        python.addAll(pairs);
        assertTrue(run(python, Map.of()).contains("4 traces checked with the official Python reader"));
        List<String> node = new ArrayList<>(List.of("node", INTEROP.resolve("check_v2_node.js").toString()));
        node.addAll(pairs);
        assertTrue(run(node, Map.of("NODE_PATH", System.getenv("SPACETOW_INTEROP_NODE_MODULES")))
                .contains("4 traces checked with @mcap/core and protobufjs"));
    }

    /** What the Java reader read: inputs, states (doubles as bits) and events (their JSON text). */
    private Path expected(Path trace) throws IOException {
        Trace t = TraceReader.read(trace);
        ObjectMapper mapper = new ObjectMapper();
        ObjectNode root = mapper.createObjectNode();
        ArrayNode inputs = root.putArray("inputs");
        for (InputFrame frame : t.inputs()) {
            inputs.add(frame.bits());
        }
        ArrayNode states = root.putArray("states");
        for (StateRecord state : t.states().values()) {
            ObjectNode s = states.addObject().put("update", state.update()).put("hash", DoubleBits.hex64(state.hash()));
            ArrayNode bodies = s.putArray("bodies");
            for (BodyRow row : state.bodies()) {
                ArrayNode bits = bodies.addObject().put("id", row.id()).put("role", row.role()).put("type", row.type())
                        .putArray("bits");
                for (BodyField field : BodyField.values()) {
                    bits.add(DoubleBits.hex(row.value(field)));
                }
            }
        }
        ArrayNode events = root.putArray("events");
        t.events().values().forEach(list -> list.forEach(events::add));
        ArrayNode contacts = root.putArray("contacts");
        for (Map.Entry<Long, List<ContactRecord>> update : t.contacts().entrySet()) {
            ArrayNode points = contacts.addObject().put("update", update.getKey()).putArray("points");
            for (ContactRecord c : update.getValue()) {
                ArrayNode bits = points.addObject().put("bodyA", c.bodyA()).put("roleA", c.roleA()).put("bodyB", c.bodyB())
                        .put("roleB", c.roleB()).putArray("bits");
                for (ContactField field : ContactField.values()) {
                    bits.add(DoubleBits.hex(c.value(field)));
                }
            }
        }
        Path out = dir.resolve(trace.getFileName() + ".expected.json");
        mapper.writeValue(out.toFile(), root);
        return out;
    }

    private String run(List<String> command, Map<String, String> environment) throws IOException, InterruptedException {
        Path log = Files.createTempFile(dir, "interop", ".log");
        ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true).redirectOutput(log.toFile());
        builder.environment().putAll(environment);
        Process process = builder.start();
        assertTrue(process.waitFor(300, TimeUnit.SECONDS), command.get(1) + " did not finish within 300 s");
        String output = Files.readString(log, StandardCharsets.UTF_8);
        assertEquals(0, process.exitValue(), output);
        return output;
    }

    /** Null when python3 has mcap 1.6.0 and mcap-protobuf-support 0.6.0 and the Node modules are there. */
    private static String missingTools() throws InterruptedException {
        String modules = System.getenv("SPACETOW_INTEROP_NODE_MODULES");
        if (modules == null || !Files.isDirectory(Path.of(modules, "@mcap", "core"))) {
            return "SPACETOW_INTEROP_NODE_MODULES must name a node_modules with @mcap/core, protobufjs and fzstd";
        }
        try {
            Process process = new ProcessBuilder("python3", "-c", "from importlib.metadata import version;"
                    + " print(version('mcap'), version('mcap-protobuf-support'))").redirectErrorStream(true).start();
            String out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
            if (!process.waitFor(60, TimeUnit.SECONDS) || process.exitValue() != 0 || !out.equals("1.6.0 0.6.0")) {
                return "python3 with mcap 1.6.0 and mcap-protobuf-support 0.6.0 is needed, found: " + out;
            }
            return null;
        } catch (IOException e) {
            return "no python3 (" + e.getMessage() + ")";
        }
    }
}
