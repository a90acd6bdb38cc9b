package spacetow.mcap;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/** Locates the shared MCAP conformance corpus beside the repository. */
public final class McapTestFiles {
    private McapTestFiles() {
    }

    /** {@code ../shared/mcap-conformance} relative to the repository root. */
    public static Path corpus() {
        String root = System.getProperty("spacetow.repo.root", ".");
        Path dir = Path.of(root).toAbsolutePath().normalize().resolveSibling("shared").resolve("mcap-conformance");
        if (!Files.isDirectory(dir)) {
            throw new IllegalStateException("MCAP conformance corpus not found at " + dir
                    + " (expected ../shared/mcap-conformance beside the repository)");
        }
        return dir;
    }

    /** Every {@code .json} of the corpus, sorted by path. */
    public static List<Path> corpusJsonFiles() throws IOException {
        try (Stream<Path> files = Files.walk(corpus())) {
            return files.filter(p -> p.toString().endsWith(".json")).sorted().collect(Collectors.toList());
        }
    }

    /** The {@code .mcap} next to a corpus {@code .json}. */
    public static Path mcapFor(Path json) {
        String name = json.getFileName().toString();
        return json.resolveSibling(name.substring(0, name.length() - ".json".length()) + ".mcap");
    }
}
