#include "runStop.H"
#include "error.H"

#include <cstdlib>

void Foam::runStop::request
(
    const std::string& where,
    std::function<void(Ostream&)> message,
    const dictionary* dict
)
{
    requested_ = true;
    where_ = where;
    message_ = std::move(message);
    dict_ = dict;
}


void Foam::runStop::stop(const std::string& written) const
{
    if (dict_)
    {
        OSstream& os = FatalIOErrorIn(where_.c_str(), *dict_);
        message_(os);
        os << written.c_str() << nl << exit(FatalIOError);
    }
    else
    {
        OSstream& os = FatalErrorIn(where_.c_str());
        message_(os);
        os << written.c_str() << nl << exit(FatalError);
    }
    std::abort();
}
