package spacetow.level;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Consumer;
import spacetow.input.FormatException;

/**
 * Reads scene and level files ({@code docs/scene-format.md}). Every mistake, from a JSON syntax
 * error to a concave polygon, is a {@link FormatException} naming file, line, column, the value
 * and what was expected.
 */
public final class SceneFiles {
    /** For texts read again (a trace's recorded level), where the reader was told when the file was new. */
    private static final Consumer<OldSpelling> IGNORED = notice -> {
    };

    private SceneFiles() {
    }

    /** A plain scene from text; {@code file} names it in messages. A level file reads as its scene. */
    public static SceneDef parseScene(String file, String text) {
        return parseScene(file, text, IGNORED);
    }

    /** As {@link #parseScene(String, String)}, telling {@code oldSpellings} of each value spelt as it used to be. */
    public static SceneDef parseScene(String file, String text, Consumer<OldSpelling> oldSpellings) {
        return new SceneReader(file, text, oldSpellings).scene();
    }

    /** A level from text; its id is {@code file} without directories and {@code .json}. */
    public static LevelDef parseLevel(String file, String text) {
        return parseLevel(file, text, IGNORED);
    }

    /** As {@link #parseLevel(String, String)}, telling {@code oldSpellings} of each value spelt as it used to be. */
    public static LevelDef parseLevel(String file, String text, Consumer<OldSpelling> oldSpellings) {
        return new SceneReader(file, text, oldSpellings).level(idOf(file));
    }

    /**
     * A scene or level file checked whole, as what its {@code format} says (a level's game part
     * too), telling {@code oldSpellings} of each value spelt as it used to be.
     */
    public static Checked check(String file, String text, Consumer<OldSpelling> oldSpellings) {
        return new SceneReader(file, text, oldSpellings).file(idOf(file));
    }

    /** A checked file: {@code level} or {@code scene}, and its scene parts. */
    public record Checked(String kind, SceneDef scene) {
    }

    public static SceneDef readScene(Path path) throws IOException {
        return parseScene(path.getFileName().toString(), Files.readString(path, StandardCharsets.UTF_8));
    }

    public static LevelDef readLevel(Path path) throws IOException {
        return parseLevel(path.getFileName().toString(), Files.readString(path, StandardCharsets.UTF_8));
    }

    static String idOf(String file) {
        String name = file.substring(file.lastIndexOf('/') + 1);
        return name.endsWith(".json") ? name.substring(0, name.length() - 5) : name;
    }
}
