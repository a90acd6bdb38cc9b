package spacetow.cli.desktop;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;
import spacetow.cli.ExitCode;
import spacetow.cli.ForceOption;
import spacetow.cli.Outputs;
import spacetow.cli.ReadLimitsMixin;
import spacetow.cli.TimeArgument;
import spacetow.cli.UserInputException;
import spacetow.desktop.FrameRender;
import spacetow.files.OutputFile;
import spacetow.desktop.TraceWindows;

/**
 * {@code spacetow render FILE --update N --out frame.png}: draws one update of a game trace as the
 * window would, without a display ({@code -Djava.awt.headless=true} works). The PNG is written to a
 * temporary file beside the target and renamed (spacetow.files.OutputFile), so a failed render
 * leaves no partial picture.
 */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = "Draw one update of a game trace to a PNG, headless.")
public final class RenderCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE", description = "The trace (.mcap) of a SpaceTow level.")
    Path file;

    @Option(names = "--update", paramLabel = "N|TIME", required = true,
            description = "The update to draw, from 1 (500), or the first update ending at a simulated time (10s).")
    String at;

    private long update;

    @Option(names = {"-o", "--out"}, paramLabel = "PNG", required = true,
            description = "Where to write the picture (.png), or - for standard output.")
    Path out;

    @Mixin
    ReadLimitsMixin limits;

    @Mixin
    ForceOption force;

    @Option(names = "--width", paramLabel = "PX", defaultValue = "960", description = "Image width (default 960).")
    int width;

    @Option(names = "--height", paramLabel = "PX", defaultValue = "540", description = "Image height (default 540).")
    int height;

    @Option(names = "--debug", description = "Draw the debug overlay (AABBs, normals, incircles, velocity and orientation lines).")
    boolean debug;

    @Option(names = "--fit", description = "Show the whole level instead of the camera's view.")
    boolean fit;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        // A picture needs no display: headless AWT draws the same pixels, and an unreachable DISPLAY cannot fail it.
        System.setProperty("java.awt.headless", "true");
        try (OutputFile png = Outputs.claimOrStandardOutput("--out", out, force.force(), List.of(file));
                TraceWindows trace = DesktopFiles.openGameTrace(file, limits.readOptions())) {
            update = TimeArgument.parse("--update", at).update(trace.run().config().deltaT());
            try {
                FrameRender.check(trace, update, width, height);
            } catch (IllegalArgumentException e) {
                throw new UserInputException(file + ": " + e.getMessage(), e);
            }
            BufferedImage image = DesktopFiles.reading(file,
                    () -> FrameRender.render(trace, update, width, height, debug, fit));
            write(image, png);
            Outputs.reportStream(png, spec.commandLine()).println("rendered update " + update + " of " + file + " to "
                    + out + " (" + width + " \u00d7 " + height + ")");
        }
        return ExitCode.OK;
    }

    private static void write(BufferedImage image, OutputFile png) {
        // The picture is encoded in memory, so ImageIO needs no cache file in the temporary folder.
        ImageIO.setUseCache(false);
        Outputs.writeInMemoryFirst("--out", png, stream -> {
            if (!ImageIO.write(image, "png", stream)) {
                throw new IllegalStateException("no PNG writer available");
            }
        });
    }
}
