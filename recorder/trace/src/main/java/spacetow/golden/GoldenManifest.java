package spacetow.golden;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import spacetow.mcap.Compression;
import spacetow.trace.RecordingOptions;

/**
 * {@code golden/manifest.json} (docs/golden.md): how goldens are recorded and one entry per golden
 * trace, in a fixed order (the order of the suite and of shards).
 */
public record GoldenManifest(int version, RecordingOptions recording, List<GoldenEntry> entries) {
    /** The only manifest version there is. */
    public static final int VERSION = 1;
    private static final ObjectMapper MAPPER = new ObjectMapper();

    public GoldenManifest {
        entries = List.copyOf(entries);
    }

    /** The entry named {@code name} ("level1-complete"), or null. */
    public GoldenEntry entry(String name) {
        for (GoldenEntry e : entries) {
            if (e.name().equals(name)) {
                return e;
            }
        }
        return null;
    }

    /** Reads and checks a manifest; every problem is a {@link GoldenException} naming the file and field. */
    public static GoldenManifest read(Path file) {
        JsonNode root;
        try {
            root = MAPPER.readTree(Files.readString(file));
        } catch (NoSuchFileException e) {
            throw new GoldenException(file + ": no such file (the golden manifest)");
        } catch (IOException e) {
            throw new GoldenException(file + ": not readable JSON: " + e.getMessage().lines().findFirst().orElse(""));
        }
        if (root == null || !root.isObject()) {
            throw new GoldenException(file + ": must be a JSON object");
        }
        int version = (int) integer(file, root, "version", "");
        if (version != VERSION) {
            throw new GoldenException(file + ": version must be " + VERSION + " but was " + version);
        }
        RecordingOptions recording = recording(file, child(file, root, "recording", ""));
        List<GoldenEntry> entries = new ArrayList<>();
        TreeSet<String> names = new TreeSet<>();
        JsonNode list = child(file, root, "entries", "");
        if (!list.isArray() || list.isEmpty()) {
            throw new GoldenException(file + ": entries must be a non-empty array");
        }
        for (JsonNode node : list) {
            String where = "entries[" + entries.size() + "]";
            GoldenEntry entry = entry(file, node, where);
            if (!names.add(entry.name())) {
                throw new GoldenException(file + ": " + where + ".trace " + entry.trace() + " is listed twice");
            }
            entries.add(entry);
        }
        GoldenOrder.check(file, entries);
        return new GoldenManifest(version, recording, entries);
    }

    /** A single entry in a file of its own (a golden added but not yet accepted). */
    static GoldenEntry entryFromFile(Path file) {
        JsonNode node;
        try {
            node = MAPPER.readTree(Files.readString(file));
        } catch (IOException e) {
            throw new GoldenException(file + ": not readable JSON: " + e.getMessage().lines().findFirst().orElse(""));
        }
        if (node == null || !node.isObject()) {
            throw new GoldenException(file + ": must be a JSON object (a manifest entry)");
        }
        return entry(file, node, "entry");
    }

    /** One entry as the manifest's one-line JSON object, keys in the documented order. */
    static String entryJson(GoldenEntry entry) {
        ObjectNode node = MAPPER.createObjectNode();
        node.put("trace", entry.trace());
        node.put("level", entry.level());
        node.put("script", entry.script());
        if (entry.isBranch()) {
            ObjectNode branch = node.putObject("branch");
            branch.put("parent", entry.branch().parent());
            branch.put("at", entry.branch().at());
        } else {
            ObjectNode config = node.putObject("config");
            for (Map.Entry<String, String> e : entry.config().entrySet()) {
                config.put(e.getKey(), e.getValue());
            }
            node.put("seed", entry.seed());
        }
        node.put("covers", entry.covers());
        try {
            return MAPPER.writeValueAsString(node);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * The manifest text with {@code entry} appended to its entries: the text is edited, not
     * re-serialised, so the hand-kept layout of the other entries stays as it is.
     */
    static String withEntry(String text, GoldenEntry entry) {
        int close = text.lastIndexOf(']');
        int last = close < 0 ? -1 : text.lastIndexOf('}', close);
        if (last < 0) {
            throw new GoldenException("golden/" + GoldenRepo.MANIFEST + ": cannot find the end of its entries array");
        }
        return text.substring(0, last + 1) + ",\n    " + entryJson(entry) + text.substring(last + 1);
    }

    private static RecordingOptions recording(Path file, JsonNode node) {
        RecordingOptions options = RecordingOptions.defaults();
        try {
            options = options.withStateEvery((int) integer(file, node, "stateEvery", "recording"))
                    .withKeyframeEvery((int) integer(file, node, "keyframeEvery", "recording"))
                    .withFormatVersion((int) integer(file, node, "formatVersion", "recording"));
            Compression compression = Compression.valueOf(text(file, node, "compression", "recording")
                    .toUpperCase(java.util.Locale.ROOT));
            int level = node.has("compressionLevel") ? (int) integer(file, node, "compressionLevel", "recording")
                    : RecordingOptions.defaultLevel(compression);
            options = options.withCompression(compression, level);
            if (node.has("chunkBytes") || node.has("flushSeconds")) {
                options = options.withFlush(node.has("chunkBytes") ? integer(file, node, "chunkBytes", "recording")
                        : options.chunkBytes(), node.has("flushSeconds")
                        ? integer(file, node, "flushSeconds", "recording") : options.flushSeconds());
            }
            return node.has("indexed") ? options.withIndexes(bool(file, node, "indexed", "recording")) : options;
        } catch (IllegalArgumentException e) {
            throw new GoldenException(file + ": recording: " + e.getMessage());
        }
    }

    private static GoldenEntry entry(Path file, JsonNode node, String where) {
        Map<String, String> config = new LinkedHashMap<>();
        JsonNode c = node.get("config");
        if (c != null) {
            if (!c.isObject()) {
                throw new GoldenException(file + ": " + where + ".config must be an object of key: value text");
            }
            for (Iterator<Map.Entry<String, JsonNode>> it = c.fields(); it.hasNext(); ) {
                Map.Entry<String, JsonNode> e = it.next();
                config.put(e.getKey(), e.getValue().asText());
            }
        }
        JsonNode seed = node.get("seed");
        GoldenBranch branch = node.has("branch") ? branch(file, node, where) : null;
        if (branch != null && seed != null) {
            throw new GoldenException(file + ": " + where + ".seed: a branch runs with its parent's seed, so it has no"
                    + " seed of its own but was given " + seed);
        }
        try {
            return new GoldenEntry(text(file, node, "trace", where), (int) integer(file, node, "level", where),
                    text(file, node, "script", where), config, seed == null ? spacetow.trace.Runs.DEFAULT_SEED : integer(file, node, "seed", where),
                    text(file, node, "covers", where), branch);
        } catch (IllegalArgumentException e) {
            throw new GoldenException(file + ": " + where + ": " + e.getMessage());
        }
    }

    /** {@code "branch": {"parent": NAME, "at": N}}. */
    private static GoldenBranch branch(Path file, JsonNode node, String where) {
        JsonNode branch = node.get("branch");
        if (!branch.isObject()) {
            throw new GoldenException(file + ": " + where + ".branch must be an object {\"parent\": NAME, \"at\": N}"
                    + " but was " + branch);
        }
        String at = where + ".branch";
        try {
            return new GoldenBranch(text(file, branch, "parent", at), integer(file, branch, "at", at));
        } catch (IllegalArgumentException e) {
            throw new GoldenException(file + ": " + where + ": " + e.getMessage());
        }
    }

    private static JsonNode child(Path file, JsonNode node, String name, String where) {
        JsonNode child = node.get(name);
        if (child == null) {
            throw new GoldenException(file + ": " + key(where, name) + " is missing");
        }
        return child;
    }

    private static long integer(Path file, JsonNode node, String name, String where) {
        JsonNode child = child(file, node, name, where);
        if (!child.isIntegralNumber()) {
            throw new GoldenException(file + ": " + key(where, name)
                    + " must be an integer but was " + child);
        }
        return child.asLong();
    }

    private static boolean bool(Path file, JsonNode node, String name, String where) {
        JsonNode child = child(file, node, name, where);
        if (!child.isBoolean()) {
            throw new GoldenException(file + ": " + key(where, name)
                    + " must be true or false but was " + child);
        }
        return child.asBoolean();
    }

    /** A field's place in messages: {@code recording.indexed}, or {@code version} at the top. */
    private static String key(String where, String name) {
        return (where.isEmpty() ? "" : where + ".") + name;
    }

    private static String text(Path file, JsonNode node, String name, String where) {
        JsonNode child = child(file, node, name, where);
        if (!child.isTextual()) {
            throw new GoldenException(file + ": " + key(where, name)
                    + " must be a string but was " + child);
        }
        return child.asText();
    }
}
