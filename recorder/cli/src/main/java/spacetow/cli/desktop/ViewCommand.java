package spacetow.cli.desktop;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;
import spacetow.cli.ExitCode;
import spacetow.cli.ReadLimitsMixin;
import spacetow.desktop.TraceWindows;
import spacetow.desktop.Viewer;

/** {@code spacetow view FILE}: plays a game trace in a window, with pause, step, seek and speed. */
@Command(name = "view", mixinStandardHelpOptions = true,
        description = "Play a game trace in a window: Space pause, Left/Right step (Shift: 5 s), click the timeline to seek, "
                + "PgUp/PgDn keyframes, Home/End, +/- speed, F3 debug, Esc quit.")
public final class ViewCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "The trace (.mcap) of a SpaceTow level.")
    Path file;

    @Mixin
    ReadLimitsMixin limits;

    @Override
    public Integer call() throws InterruptedException, IOException {
        try (TraceWindows trace = DesktopFiles.openGameTrace(file, limits.readOptions())) {
            DesktopFiles.requireDisplay("view");
            Viewer.run(trace, file.getFileName().toString());
        }
        return ExitCode.OK;
    }
}
