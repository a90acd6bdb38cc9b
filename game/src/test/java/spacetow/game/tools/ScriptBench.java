package spacetow.game.tools;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;

/**
 * Measures updates per second of headless replays of each level's completing script at the
 * level's own (default) world configuration: {@code ScriptBench [repository root] [runs]}. All
 * scripts are first replayed three times to warm up the JIT, then each {@code runs} times; the
 * median run is reported. Wall time is read here only, around whole replays, never inside the
 * simulation.
 */
public final class ScriptBench {
    private ScriptBench() {
    }

    public static void main(String[] args) throws IOException {
        Path root = Path.of(args.length > 0 ? args[0] : ".");
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 5;
        LevelCatalog catalog = LevelCatalog.shipped();
        InputScript[] scripts = new InputScript[catalog.size()];
        for (int level = 0; level < catalog.size(); level++) {
            String name = catalog.level(level).id() + "-complete.txt";
            scripts[level] = InputScript.read(root.resolve("fixtures").resolve("inputs").resolve(name));
        }
        for (int warm = 0; warm < 3; warm++) {
            for (int level = 0; level < catalog.size(); level++) {
                replay(catalog, level, scripts[level]);
            }
        }
        System.out.printf("%-8s %8s %12s %14s %14s%n", "level", "updates", "median ms", "updates/s", "sim s per s");
        for (int level = 0; level < catalog.size(); level++) {
            long[] nanos = new long[runs];
            for (int r = 0; r < runs; r++) {
                long start = System.nanoTime();
                replay(catalog, level, scripts[level]);
                nanos[r] = System.nanoTime() - start;
            }
            Arrays.sort(nanos);
            double seconds = nanos[runs / 2] / 1e9;
            double rate = scripts[level].size() / seconds;
            double deltaT = catalog.level(level).scene().world().deltaT();
            System.out.printf("%-8s %8d %12.1f %14.0f %14.1f%n", catalog.level(level).id(), scripts[level].size(),
                    seconds * 1e3, rate, rate * deltaT);
        }
    }

    private static void replay(LevelCatalog catalog, int level, InputScript script) {
        GameSession session = new GameSession(catalog.levels(), level, 1L);
        for (InputFrame frame : script.frames()) {
            session.step(frame);
        }
    }
}
