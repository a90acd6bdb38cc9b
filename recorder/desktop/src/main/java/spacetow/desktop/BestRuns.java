package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Iterator;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;

/**
 * The best run of each level, kept in {@code best-runs.json} in the user's config folder
 * ({@code $XDG_CONFIG_HOME/spacetow}, or {@code ~/.config/spacetow}). A run is better when it took
 * fewer updates, or as many with less fuel. The file is written to a temporary file beside it and
 * renamed, so it is never half written; a damaged or unreadable file is reported once (through
 * {@link #takeProblem}) and replaced by the next best run, never an error in the game.
 */
final class BestRuns {
    static final String FILE_NAME = "best-runs.json";
    private static final int FORMAT = 1;
    private static final ObjectMapper JSON = new ObjectMapper();

    /** One completed level: how long it took and the fuel it used. */
    record Run(long updates, double seconds, double fuel) {
        boolean beats(Run other) {
            return updates < other.updates() || (updates == other.updates() && fuel < other.fuel());
        }
    }

    private final Path file;
    private final TreeMap<String, Run> best = new TreeMap<>();
    private String problem;

    private BestRuns(Path file) {
        this.file = file;
    }

    /** The file under {@code $XDG_CONFIG_HOME/spacetow}, or {@code ~/.config/spacetow} when that is unset. */
    static Path defaultFile() {
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path config = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return config.resolve("spacetow").resolve(FILE_NAME);
    }

    /** The best runs in {@code file}; none when it does not exist; a damaged file is noted and treated as empty. */
    static BestRuns open(Path file) {
        BestRuns runs = new BestRuns(file);
        try {
            runs.read(Files.readString(file, StandardCharsets.UTF_8));
        } catch (NoSuchFileException e) {
            // No run completed yet.
        } catch (IOException | RuntimeException e) {
            runs.best.clear();
            runs.problem = file + " is damaged (" + reason(e) + "); it will be replaced by your next best run";
        }
        return runs;
    }

    private void read(String text) throws IOException {
        JsonNode root = JSON.readTree(text);
        if (root == null || !root.isObject() || root.path("format").asInt(-1) != FORMAT
                || !root.path("levels").isObject()) {
            throw new IOException("expected {\"format\": " + FORMAT + ", \"levels\": {...}}");
        }
        for (Iterator<Map.Entry<String, JsonNode>> it = root.get("levels").fields(); it.hasNext();) {
            Map.Entry<String, JsonNode> entry = it.next();
            JsonNode run = entry.getValue();
            if (!run.path("updates").canConvertToLong() || !run.path("seconds").isNumber() || !run.path("fuel").isNumber()
                    || run.get("updates").asLong() < 1) {
                throw new IOException("level '" + entry.getKey() + "' needs updates >= 1, seconds and fuel");
            }
            best.put(entry.getKey(), new Run(run.get("updates").asLong(), run.get("seconds").asDouble(),
                    run.get("fuel").asDouble()));
        }
    }

    /** The key of a level's best run: its id, with {@code +assist} for runs flown with the flight assist. */
    static String key(String levelId, boolean assist) {
        return assist ? levelId + "+assist" : levelId;
    }

    Path file() {
        return file;
    }

    /** The best run of the level with id {@code levelId}, if one was completed. */
    Optional<Run> best(String levelId) {
        return Optional.ofNullable(best.get(levelId));
    }

    /**
     * Keeps {@code run} when it beats the level's best (or is its first) and saves the file;
     * returns true when it is the new best. A failure to save is noted for {@link #takeProblem}.
     */
    boolean offer(String levelId, Run run) {
        Run previous = best.get(levelId);
        if (previous != null && !run.beats(previous)) {
            return false;
        }
        best.put(levelId, run);
        try {
            save();
        } catch (IOException | RuntimeException e) {
            problem = "could not save best runs to " + file + " (" + reason(e) + ")";
        }
        return true;
    }

    /** What went wrong with the file since last asked, or null: each problem is reported once. */
    String takeProblem() {
        String p = problem;
        problem = null;
        return p;
    }

    private void save() throws IOException {
        ObjectNode root = JSON.createObjectNode();
        root.put("format", FORMAT);
        ObjectNode levels = root.putObject("levels");
        for (Map.Entry<String, Run> entry : best.entrySet()) {
            ObjectNode run = levels.putObject(entry.getKey());
            run.put("updates", entry.getValue().updates());
            run.put("seconds", entry.getValue().seconds());
            run.put("fuel", entry.getValue().fuel());
        }
        Path dir = file.toAbsolutePath().getParent();
        Files.createDirectories(dir);
        Path temp = Files.createTempFile(dir, "." + FILE_NAME + ".", ".tmp");
        try {
            Files.writeString(temp, JSON.writerWithDefaultPrettyPrinter().writeValueAsString(root) + "\n",
                    StandardCharsets.UTF_8);
            Files.move(temp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } finally {
            Files.deleteIfExists(temp);
        }
    }

    private static String reason(Exception e) {
        String message = e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
        int newline = message.indexOf('\n');
        return newline < 0 ? message : message.substring(0, newline);
    }
}
