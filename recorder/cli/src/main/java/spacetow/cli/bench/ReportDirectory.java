package spacetow.cli.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import spacetow.cli.UserInputException;

/**
 * Where a bench command that writes a report puts it: the published folder under docs/accuracy
 * only with {@code --write-docs}, else {@code --out-dir}, else a folder under target/bench.
 *
 * @param dir the folder the report goes to
 * @param replace whether earlier files there may be replaced: always for the build folder, which is
 *     rewritten like any build output, and for the published one, named on purpose; for a folder
 *     the user gave, only with {@code --force}
 */
record ReportDirectory(Path dir, boolean replace) {

    static ReportDirectory choose(Path root, String name, boolean writeDocs, Path outDir, boolean force) {
        if (writeDocs && outDir != null) {
            throw new UserInputException("--write-docs and --out-dir name two places; give one of them");
        }
        Path dir = folder(root, name, writeDocs, outDir);
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new UserInputException("--out-dir " + dir + " exists and is not a directory");
        }
        return new ReportDirectory(dir, writeDocs || outDir == null || force);
    }

    /** The folder alone; {@code name} is the report's folder under docs/accuracy or target/bench. */
    static Path folder(Path root, String name, boolean writeDocs, Path outDir) {
        Path docs = root.resolve("docs").resolve("accuracy");
        if (writeDocs) {
            return name.equals("accuracy") ? docs : docs.resolve(name);
        }
        return outDir != null ? outDir : root.resolve("target").resolve("bench").resolve(name);
    }
}
