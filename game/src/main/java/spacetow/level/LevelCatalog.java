package spacetow.level;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import spacetow.input.Echo;
import spacetow.input.FormatException;

/**
 * The levels shipped with the game, in play order, read from the class path: {@code
 * spacetow/levels/index.json} lists the level files ({@code {"format": "spacetow-level-index",
 * "version": 1, "levels": ["level1.json", ...]}}), each a file beside it. Adding a level is adding
 * its file and one line to the index; no code changes.
 */
public final class LevelCatalog {
    static final String DIRECTORY = "spacetow/levels/";
    static final String INDEX = "index.json";

    private final List<LevelDef> levels;

    private LevelCatalog(List<LevelDef> levels) {
        this.levels = List.copyOf(levels);
    }

    /** The shipped levels; a broken index or level file is a {@link FormatException}. */
    public static LevelCatalog shipped() {
        return load(LevelCatalog.class.getClassLoader(), DIRECTORY);
    }

    static LevelCatalog load(ClassLoader loader, String directory) {
        String indexName = directory + INDEX;
        JsonSource source = new JsonSource(indexName, resource(loader, indexName));
        Fields index = Fields.top(source, new NodeParser(source).parse());
        String format = index.string("format");
        if (!format.equals("spacetow-level-index")) {
            throw index.fail("format", "format must be 'spacetow-level-index' but was " + Echo.quote(format));
        }
        int version = index.integer("version", Integer.MIN_VALUE, Integer.MAX_VALUE);
        if (version != 1) {
            throw index.fail("version", "version must be 1 but was " + version);
        }
        Set<String> seen = new LinkedHashSet<>();
        List<LevelDef> levels = index.list("levels", true, e -> {
            String file = e.string();
            if (!seen.add(file)) {
                throw e.fail(e.path() + " " + Echo.quote(file) + " is listed twice, expected each level once");
            }
            if (file.contains("/") || !file.endsWith(".json")) {
                throw e.fail(e.path() + " must be a file name ending in .json beside the index but was " + Echo.quote(file));
            }
            String text = loader.getResource(directory + file) == null ? null : resource(loader, directory + file);
            if (text == null) {
                throw e.fail(e.path() + " names a missing file '" + directory + file + "'");
            }
            return SceneFiles.parseLevel(directory + file, text);
        });
        index.finish();
        if (levels.isEmpty()) {
            throw index.fail("levels", "levels is empty, expected at least one level file");
        }
        return new LevelCatalog(levels);
    }

    private static String resource(ClassLoader loader, String name) {
        try (InputStream in = loader.getResourceAsStream(name)) {
            if (in == null) {
                throw new FormatException(name, 0, 0, "resource not found on the class path");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read resource " + name, e);
        }
    }

    /** The levels in play order. */
    public List<LevelDef> levels() {
        return levels;
    }

    public int size() {
        return levels.size();
    }

    /** The level at {@code index} (0-based), with a clear message when out of range. */
    public LevelDef level(int index) {
        if (index < 0 || index >= levels.size()) {
            throw new IllegalArgumentException("level number must be from 1 to " + levels.size() + " but was "
                    + (index + 1));
        }
        return levels.get(index);
    }

    /** The level with this id ("level2"), or an exception listing the ids there are. */
    public LevelDef byId(String id) {
        List<String> ids = new ArrayList<>();
        for (LevelDef level : levels) {
            if (level.id().equals(id)) {
                return level;
            }
            ids.add(level.id());
        }
        throw new IllegalArgumentException("no level " + Echo.quote(id) + ", expected one of " + String.join(", ", ids));
    }

    /** The 0-based position of {@code id} in play order. */
    public int indexOf(String id) {
        return levels.indexOf(byId(id));
    }
}
