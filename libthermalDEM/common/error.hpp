// Errors raised by libthermalDEM on bad input.
//
// The library knows nothing of OpenFOAM, so it cannot raise a FatalIOError itself. It throws
// InputError carrying the pieces such a message needs (where, keyword, value, what is valid);
// the solver catches it and turns it into a FatalIOError against the dictionary it read.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace thermalDEM {

class InputError : public std::runtime_error
{
public:
    // where: the object at fault ("material aluminium", "particle 17", "dragModel")
    // keyword: the setting at fault; value: what was given; valid: what would be accepted
    InputError(std::string where, std::string keyword, std::string value, std::string valid)
    :
        std::runtime_error(compose(where, keyword, value, valid)),
        where_(std::move(where)), keyword_(std::move(keyword)),
        value_(std::move(value)), valid_(std::move(valid))
    {}

    const std::string& where() const { return where_; }
    const std::string& keyword() const { return keyword_; }
    const std::string& value() const { return value_; }
    const std::string& valid() const { return valid_; }

private:
    static std::string compose(const std::string& where, const std::string& keyword,
                               const std::string& value, const std::string& valid)
    {
        std::ostringstream os;
        os << where << ": " << keyword << " = " << value << " is not valid; expected " << valid;
        return os.str();
    }

    std::string where_, keyword_, value_, valid_;
};

// Turn a number into text for an error message, with enough digits to be recognised.
template<class T>
std::string str(const T& v)
{
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
}

} // namespace thermalDEM
