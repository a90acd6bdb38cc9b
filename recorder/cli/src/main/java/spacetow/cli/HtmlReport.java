package spacetow.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import spacetow.trace.diff.HtmlPage;

/**
 * {@code --html DIR}: writes a self-contained report as {@code DIR/index.html} (the directory is
 * created if its parent exists), through a temporary file and a rename.
 */
final class HtmlReport {
    static final String INDEX = "index.html";

    private HtmlReport() {
    }

    /** Checks that {@code dir} can hold the report, before any work is done. */
    static void checkOutput(Path dir) {
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new UserInputException("--html " + dir + " is a file, expected a directory for the report");
        }
        Path parent = dir.toAbsolutePath().getParent();
        if (parent != null && !Files.isDirectory(parent)) {
            throw new UserInputException("--html " + dir + ": directory " + parent + " does not exist");
        }
    }

    /** Writes the page and returns its path. */
    static Path write(Path dir, String title, String body) throws IOException {
        Files.createDirectories(dir);
        Path index = dir.resolve(INDEX);
        Path partial = dir.resolve(INDEX + ".partial");
        try {
            Files.writeString(partial, HtmlPage.render(title, body), StandardCharsets.UTF_8);
            Files.move(partial, index, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } finally {
            Files.deleteIfExists(partial);
        }
        return index;
    }
}
