package spacetow.golden;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/** The real repository's goldens, and small copies of it for tests that change files. */
public final class GoldenFixtures {
    /**
     * A configuration that stands for a change to the engine: one position-correction pass more
     * than the goldens were recorded with (2), so a run of an entry with it departs from the stored
     * golden at the first contact that needs correcting, and matches it before.
     */
    public static final Map<String, String> CHANGED_RUN = Map.of("positionPasses", "3");

    private GoldenFixtures() {
    }

    /** {@code entry} run with {@code config}: what the code records for it then differs from its golden. */
    public static GoldenEntry withConfig(GoldenEntry entry, Map<String, String> config) {
        return new GoldenEntry(entry.trace(), entry.level(), entry.script(), config, entry.seed(), entry.covers());
    }

    /**
     * Rewrites {@code repo}'s manifest so every entry runs with {@code config} (for a process that
     * reads the manifest itself); returns the repository with the manifest read again.
     */
    public static GoldenRepo withManifestConfig(GoldenRepo repo, Map<String, String> config) throws IOException {
        ObjectMapper mapper = new ObjectMapper();
        Path file = repo.goldenDir().resolve(GoldenRepo.MANIFEST);
        ObjectNode manifest = (ObjectNode) mapper.readTree(file.toFile());
        for (JsonNode entry : manifest.get("entries")) {
            ObjectNode values = mapper.createObjectNode();
            config.forEach(values::put);
            ((ObjectNode) entry).set("config", values);
        }
        mapper.writerWithDefaultPrettyPrinter().writeValue(file.toFile(), manifest);
        return GoldenRepo.at(repo.root());
    }

    /** The checkout the tests run in. */
    public static GoldenRepo repo() {
        return GoldenRepo.locate(Path.of(""));
    }

    /**
     * A repository in {@code dir} holding only the goldens {@code names} (copied, with their
     * scripts) and a manifest listing just them, so a test can change files freely.
     */
    public static GoldenRepo copy(Path dir, String... names) throws IOException {
        GoldenRepo real = repo();
        ObjectMapper mapper = new ObjectMapper();
        ObjectNode manifest = (ObjectNode) mapper.readTree(real.goldenDir().resolve(GoldenRepo.MANIFEST).toFile());
        ArrayNode kept = mapper.createArrayNode();
        Files.createDirectories(dir.resolve("golden"));
        for (JsonNode entry : manifest.get("entries")) {
            String trace = entry.get("trace").asText();
            if (List.of(names).contains(trace.substring(0, trace.length() - ".mcap".length()))) {
                kept.add(entry);
                Files.copy(real.goldenDir().resolve(trace), dir.resolve("golden").resolve(trace));
                Path script = dir.resolve(entry.get("script").asText());
                Files.createDirectories(script.getParent());
                if (!Files.exists(script)) {
                    Files.copy(real.root().resolve(entry.get("script").asText()), script);
                }
            }
        }
        manifest.set("entries", kept);
        mapper.writerWithDefaultPrettyPrinter().writeValue(dir.resolve("golden").resolve(GoldenRepo.MANIFEST).toFile(),
                manifest);
        return GoldenRepo.at(dir);
    }
}
