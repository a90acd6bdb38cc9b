package spacetow.fuzz;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import spacetow.game.GameSession;
import spacetow.input.FormatException;
import spacetow.level.LevelDef;
import spacetow.level.SceneBuilder;
import spacetow.level.SceneDef;
import spacetow.level.SceneFiles;

/**
 * The level loader: each case is read as a level and a game session built from it (every body,
 * shape and connector made), and read as a plain scene and built. Documented rejection:
 * {@link FormatException}.
 */
final class LevelTarget implements FuzzTarget {
    private static final String[] SHIPPED = {"level1.json", "level2.json", "level3.json"};

    @Override
    public String name() {
        return "level";
    }

    /** The shipped levels. */
    @Override
    public List<byte[]> corpus() {
        List<byte[]> files = new ArrayList<>();
        for (String name : SHIPPED) {
            try (InputStream in = LevelTarget.class.getClassLoader().getResourceAsStream("spacetow/levels/" + name)) {
                if (in == null) {
                    throw new IllegalStateException("shipped level " + name + " is missing from the class path");
                }
                files.add(in.readAllBytes());
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return files;
    }

    @Override
    public boolean text() {
        return true;
    }

    @Override
    public void exercise(byte[] data) {
        String text = new String(data, StandardCharsets.UTF_8);
        FormatException rejected = null;
        try {
            LevelDef level = SceneFiles.parseLevel("fuzz.json", text);
            new GameSession(List.of(level), 0, 1);
        } catch (FormatException e) {
            rejected = e;
        }
        try {
            SceneDef scene = SceneFiles.parseScene("fuzz.json", text);
            SceneBuilder.build(scene);
        } catch (FormatException e) {
            rejected = rejected == null ? e : rejected;
        }
        if (rejected != null) {
            throw rejected;
        }
    }

    @Override
    public boolean documented(Throwable failure) {
        return failure instanceof FormatException;
    }
}
