package spacetow.cli.bench;

import java.nio.file.Path;

/** The repository checkout the bench commands read fixtures from and write docs into. */
final class RepoRoot {
    private RepoRoot() {
    }

    /** {@code -Dspacetow.repo.root} (set by the ./spacetow launcher), else the working directory. */
    static Path get() {
        return Path.of(System.getProperty("spacetow.repo.root", ".")).toAbsolutePath().normalize();
    }
}
