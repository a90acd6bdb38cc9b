package spacetow.files;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.LinkOption;
import java.nio.file.OpenOption;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * A file made beside another under a name no one else uses ({@code NAME.<unique>.SUFFIX}), created
 * new and never through a link planted at that name: the temporary and scratch files of every
 * output are made this way.
 */
public final class NewSibling {
    private static final int ATTEMPTS = 11;

    /** The file made and the channel it is open through. */
    public record Created(Path path, FileChannel channel) {
    }

    private NewSibling() {
    }

    /**
     * Creates {@code NAME.<unique>.SUFFIX} beside {@code destination}, open with {@code modes};
     * a name that is taken is drawn again, a few times.
     */
    public static Created create(Path destination, String suffix, OpenOption... modes) throws IOException {
        Set<OpenOption> options = new LinkedHashSet<>(List.of(modes));
        options.add(StandardOpenOption.CREATE_NEW);
        options.add(LinkOption.NOFOLLOW_LINKS);
        for (int attempt = 1; ; attempt++) {
            Path candidate = destination.resolveSibling(destination.getFileName() + "."
                    + RandomHex.digits(8) + "." + suffix);
            try {
                return new Created(candidate, FileChannel.open(candidate, options));
            } catch (FileAlreadyExistsException e) {
                if (attempt == ATTEMPTS) {
                    throw e;
                }
            }
        }
    }
}
