package spacetow.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import spacetow.trace.diff.HtmlPage;

/**
 * {@code --html DIR}: writes a self-contained report as {@code DIR/index.html} (the directory is
 * created if its parent exists). The index is an output like any other (spacetow.files.OutputFile):
 * always replaced, but never when it is a device, a FIFO or a socket, never through a link planted
 * at its temporary name, and never while another process writes it.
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
        if (Files.isDirectory(dir)) {
            Outputs.checkReplaceable("--html", dir.resolve(INDEX), List.of());
        }
    }

    /**
     * Writes the page and returns its path; {@code option} names the output in errors (null when
     * the command chose the folder itself).
     */
    static Path write(String option, Path dir, String title, String body) {
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw Outputs.writeFailed(option, dir, e);
        }
        Path index = dir.resolve(INDEX);
        Outputs.replaceWhole(option, index, List.of(), HtmlPage.render(title, body).getBytes(StandardCharsets.UTF_8));
        return index;
    }
}
