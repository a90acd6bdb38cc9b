package spacetow.mcap;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.nio.channels.SeekableByteChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files from our writer (zstd, lz4 and no compression; chunked and unchunked) read by the official
 * Python reader, mcap 1.6.0, with CRC validation on, must give back exactly the schemas, channels,
 * messages, attachments and metadata written, and pass our doctor; and files from the official
 * Python writer must read back the same way with our readers. Without python3 and mcap 1.6.0 the
 * tests are skipped, except in CI (CI=true), where they fail: CI installs them.
 */
class OfficialReaderInteropTest {
    private static final String REQUIRED_VERSION = "1.6.0";
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final int MESSAGES = 400;

    @TempDir
    Path dir;

    @Test
    void officialPythonReaderReadsEveryVariantBack() throws IOException, InterruptedException {
        requireOfficialReader();
        Map<String, McapWriterOptions> variants = new LinkedHashMap<>();
        for (Compression c : Compression.values()) {
            variants.put("chunked-" + c, McapWriterOptions.builder().compression(c).chunkSize(4096).build());
            variants.put("one-chunk-" + c, McapWriterOptions.builder().compression(c).build());
        }
        variants.put("unchunked", McapWriterOptions.builder().chunked(false).build());
        variants.put("unchunked-no-index", McapWriterOptions.builder().chunked(false).indexes(false)
                .summaryOffsets(false).build());
        List<String> paths = new ArrayList<>();
        for (Map.Entry<String, McapWriterOptions> variant : variants.entrySet()) {
            Path file = Files.write(dir.resolve(variant.getKey() + ".mcap"), SampleFiles.write(variant.getValue(), MESSAGES));
            paths.add(file.toString());
            try (SeekableByteChannel channel = Files.newByteChannel(file)) {
                assertEquals(List.of(), McapDoctor.check(channel).problems(), variant.getKey());
            }
        }
        JsonNode result = runPython(paths);
        assertEquals(REQUIRED_VERSION, result.get("mcap_version").asText());
        // Through text, so that numbers get the same node types as in the parsed Python output.
        JsonNode expected = JSON.readTree(JSON.writeValueAsString(expected()));
        for (String path : paths) {
            JsonNode actual = result.get("files").get(path);
            for (String field : List.of("header", "schemas", "channels", "indexed_messages", "streamed_messages")) {
                assertSame(expected.get(field), actual.get(field), path + ": " + field);
            }
            // The official indexed reader finds attachments and metadata only through their indexes.
            boolean indexed = !path.endsWith("no-index.mcap");
            for (String field : List.of("attachments", "metadata")) {
                assertSame(indexed ? expected.get(field) : JSON.createArrayNode(), actual.get(field), path + ": " + field);
            }
            assertEquals(MESSAGES, actual.get("statistics").get(0).asLong(), path);
        }
    }

    @Test
    void ourReadersReadTheOfficialWritersFiles() throws IOException, InterruptedException {
        requireOfficialReader();
        Path description = dir.resolve("description.json");
        JSON.writeValue(description.toFile(), description());
        Path script = copyScript("official_writer.py");
        Path stderr = dir.resolve("writer.err");
        Process process = new ProcessBuilder("python3", script.toString(), description.toString(), dir.toString())
                .redirectError(stderr.toFile()).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        assertTrue(process.waitFor(120, TimeUnit.SECONDS), "official writer did not finish within 120 s");
        assertEquals(0, process.exitValue(), "official writer failed: " + Files.readString(stderr));
        List<Message> expected = SampleFiles.messages(MESSAGES);
        for (String name : List.of("py-zstd", "py-lz4", "py-none", "py-unchunked")) {
            Path file = dir.resolve(name + ".mcap");
            try (InputStream in = Files.newInputStream(file)) {
                List<Message> streamed = new ArrayList<>();
                McapStreamReader reader = new McapStreamReader(in);
                for (McapRecord r = reader.next(); r != null; r = reader.next()) {
                    if (r instanceof Message m) {
                        streamed.add(m);
                    }
                }
                assertEquals(expected, streamed, name + " streamed");
            }
            try (McapIndexedReader reader = McapIndexedReader.open(file)) {
                assertEquals(new Header("spacetow-test", "spacetow-mcap"), reader.header(), name);
                assertEquals(List.of(SampleFiles.POSE, SampleFiles.EVENT), List.copyOf(reader.summary().schemas().values()));
                assertEquals(List.of(SampleFiles.STATE, SampleFiles.EVENTS, SampleFiles.RAW),
                        List.copyOf(reader.summary().channels().values()), name);
                List<Message> indexed = new ArrayList<>();
                for (MessageView view : reader.readMessages(MessageQuery.all())) {
                    indexed.add(view.message());
                }
                assertEquals(expected, indexed, name + " indexed");
                assertEquals("half way", new String(reader.readAttachment(reader.summary().attachmentIndexes().get(0)).data(),
                        StandardCharsets.UTF_8), name);
            }
            try (SeekableByteChannel channel = Files.newByteChannel(file)) {
                assertEquals(List.of(), McapDoctor.check(channel).problems(), name);
            }
        }
    }

    /** The sample recording as the official writer's input (ids are assigned by it in this order). */
    private static JsonNode description() {
        HexFormat hex = HexFormat.of();
        ObjectNode root = JSON.createObjectNode();
        root.putArray("header").add("spacetow-test").add("spacetow-mcap");
        ArrayNode schemas = root.putArray("schemas");
        for (Schema s : List.of(SampleFiles.POSE, SampleFiles.EVENT)) {
            schemas.addArray().add(s.name()).add(s.encoding()).add(hex.formatHex(s.data()));
        }
        ArrayNode channels = root.putArray("channels");
        for (Channel c : List.of(SampleFiles.STATE, SampleFiles.EVENTS, SampleFiles.RAW)) {
            ObjectNode metadata = JSON.createObjectNode();
            new TreeMap<>(c.metadata()).forEach(metadata::put);
            channels.addArray().add(c.topic()).add(c.messageEncoding()).add(c.schemaId()).add(metadata);
        }
        ArrayNode messages = root.putArray("messages");
        for (Message m : SampleFiles.messages(MESSAGES)) {
            messages.addArray().add(m.channelId()).add(m.sequence()).add(m.logTime()).add(m.publishTime())
                    .add(hex.formatHex(m.data()));
        }
        root.putArray("attachment").add(5).add(6).add("notes.txt").add("text/plain")
                .add(hex.formatHex("half way".getBytes(StandardCharsets.UTF_8)));
        ObjectNode run = JSON.createObjectNode();
        run.put("level", "1");
        run.put("seed", "42");
        root.putArray("metadata").add("run").add(run);
        return root;
    }

    private Path copyScript(String name) throws IOException {
        Path script = dir.resolve(name);
        try (InputStream in = OfficialReaderInteropTest.class.getResourceAsStream(name)) {
            Files.copy(in, script);
        }
        return script;
    }

    /** Equality with a short message: the first differing element, not both whole documents. */
    private static void assertSame(JsonNode expected, JsonNode actual, String what) {
        if (expected.equals(actual)) {
            return;
        }
        if (expected.isArray() && actual != null && actual.isArray()) {
            for (int i = 0; i < Math.min(expected.size(), actual.size()); i++) {
                if (!expected.get(i).equals(actual.get(i))) {
                    fail(what + ": element " + i + " expected " + expected.get(i) + " but was " + actual.get(i));
                }
            }
            fail(what + ": expected " + expected.size() + " elements but got " + actual.size());
        }
        fail(what + ": expected " + expected + " but was " + actual);
    }

    /** What the official reader must report for every file from {@link SampleFiles#write}. */
    private static JsonNode expected() {
        HexFormat hex = HexFormat.of();
        ObjectNode root = JSON.createObjectNode();
        root.putArray("header").add("spacetow-test").add("spacetow-mcap");
        ArrayNode schemas = root.putArray("schemas");
        for (Schema s : List.of(SampleFiles.POSE, SampleFiles.EVENT)) {
            schemas.addArray().add(s.id()).add(s.name()).add(s.encoding()).add(hex.formatHex(s.data()));
        }
        ArrayNode channels = root.putArray("channels");
        for (Channel c : List.of(SampleFiles.STATE, SampleFiles.EVENTS, SampleFiles.RAW)) {
            ObjectNode metadata = JSON.createObjectNode();
            new TreeMap<>(c.metadata()).forEach(metadata::put);
            channels.addArray().add(c.id()).add(c.schemaId()).add(c.topic()).add(c.messageEncoding()).add(metadata);
        }
        ArrayNode messages = JSON.createArrayNode();
        for (Message m : SampleFiles.messages(MESSAGES)) {
            messages.addArray().add(m.channelId()).add(m.sequence()).add(m.logTime()).add(m.publishTime())
                    .add(hex.formatHex(m.data()));
        }
        root.set("indexed_messages", messages);
        root.set("streamed_messages", messages);
        root.putArray("attachments").addArray().add("notes.txt").add("text/plain").add(5).add(6)
                .add(hex.formatHex("half way".getBytes(StandardCharsets.UTF_8)));
        ObjectNode run = JSON.createObjectNode();
        run.put("level", "1");
        run.put("seed", "42");
        root.putArray("metadata").addArray().add("run").add(run);
        return root;
    }

    private static void requireOfficialReader() throws InterruptedException {
        String found = pythonMcapVersion();
        if (REQUIRED_VERSION.equals(found)) {
            return;
        }
        String problem = "python3 with mcap " + REQUIRED_VERSION + " is needed (pip install mcap==" + REQUIRED_VERSION
                + "), found: " + found;
        if ("true".equals(System.getenv("CI"))) {
            fail(problem);
        }
        Assumptions.abort(problem);
    }

    private static String pythonMcapVersion() throws InterruptedException {
        try {
            Process process = new ProcessBuilder("python3", "-c",
                    "from importlib.metadata import version; print(version('mcap'))").redirectErrorStream(true).start();
            String out = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
            if (!process.waitFor(60, TimeUnit.SECONDS)) {
                process.destroyForcibly();
                return "no answer from python3 within 60 s";
            }
            return process.exitValue() == 0 ? out : "error: " + out.lines().reduce((a, b) -> b).orElse("");
        } catch (IOException e) {
            return "no python3 (" + e.getMessage() + ")";
        }
    }

    private JsonNode runPython(List<String> files) throws IOException, InterruptedException {
        Path script = copyScript("official_reader.py");
        List<String> command = new ArrayList<>(List.of("python3", script.toString()));
        command.addAll(files);
        Path stderr = dir.resolve("python.err");
        Process process = new ProcessBuilder(command).redirectError(stderr.toFile()).start();
        byte[] out = process.getInputStream().readAllBytes();
        assertTrue(process.waitFor(120, TimeUnit.SECONDS), "official reader did not finish within 120 s");
        assertEquals(0, process.exitValue(), "official reader failed: " + Files.readString(stderr));
        return JSON.readTree(out);
    }
}
